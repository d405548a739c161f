#include "geometry/scene.hpp"

#include <algorithm>
#include <stdexcept>

namespace corvid::geometry {

namespace {

Eigen::VectorXd defaultJointQ(JointType t) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(jointDim(t));
  if (t == JointType::kFree) q(3) = 1.0;
  return q;
}

void normaliseLimits(Joint& j) {
  const double inf = std::numeric_limits<double>::infinity();
  if (j.lower.size() == 0) j.lower = JointVector::Constant(j.dim(), -inf);
  if (j.upper.size() == 0) j.upper = JointVector::Constant(j.dim(), inf);
  if (j.lower.size() != j.dim() || j.upper.size() != j.dim())
    throw std::invalid_argument("joint '" + j.name + "' of type " + jointTypeName(j.type) +
                                " needs " + std::to_string(j.dim()) + " limits per side, got " +
                                std::to_string(j.lower.size()) + " and " +
                                std::to_string(j.upper.size()));
}

}  // namespace

int Scene::addFrame(Frame f, const Eigen::VectorXd& q0) {
  if (f.name.empty()) throw std::invalid_argument("a frame needs a name");
  if (byName_.count(f.name)) throw std::invalid_argument("frame '" + f.name + "' exists already");
  if (f.parent < -1 || f.parent >= numFrames())
    throw std::invalid_argument("frame '" + f.name + "': parent index " + std::to_string(f.parent) +
                                " is not an existing frame");
  std::string bad = f.shape.validate();
  if (!bad.empty()) throw std::invalid_argument("frame '" + f.name + "': " + bad);
  if (f.joint.type == JointType::kRevolute || f.joint.type == JointType::kPrismatic) {
    if (!(f.joint.axis.norm() > 1e-12))
      throw std::invalid_argument("frame '" + f.name + "': joint axis must be non-zero");
    f.joint.axis.normalize();
  }
  normaliseLimits(f.joint);
  Eigen::VectorXd qj = q0.size() == 0 ? defaultJointQ(f.joint.type) : q0;
  if (qj.size() != f.joint.dim())
    throw std::invalid_argument("frame '" + f.name + "': joint has " +
                                std::to_string(f.joint.dim()) + " q entries, got " +
                                std::to_string(qj.size()) + " initial values");
  std::vector<Eigen::VectorXd> values = jointValues();
  values.push_back(qj);
  byName_[f.name] = numFrames();
  frames_.push_back(std::move(f));
  rebuild(values);
  return numFrames() - 1;
}

int Scene::find(const std::string& name) const {
  auto it = byName_.find(name);
  return it == byName_.end() ? -1 : it->second;
}

int Scene::index(const std::string& name) const {
  int i = find(name);
  if (i < 0) throw std::out_of_range("no frame named '" + name + "'");
  return i;
}

std::vector<int> Scene::framesWithRole(Role r) const {
  std::vector<int> out;
  for (int i = 0; i < numFrames(); ++i)
    if (frames_[static_cast<size_t>(i)].hasRole(r)) out.push_back(i);
  return out;
}

int Scene::findBlock(int frame, int generation) const {
  for (size_t k = 0; k < blocks_.size(); ++k)
    if (blocks_[k].frame == frame && blocks_[k].generation == generation)
      return static_cast<int>(k);
  return -1;
}

void Scene::setQ0(const Eigen::VectorXd& q) {
  if (q.size() != numQ_)
    throw std::invalid_argument("setQ0: q has size " + std::to_string(q.size()) +
                                ", the scene has " + std::to_string(numQ_) + " q entries");
  q0_ = q;
}

Eigen::VectorXd Scene::qLower() const {
  Eigen::VectorXd lo(numQ_);
  for (const auto& b : blocks_)
    lo.segment(b.start, b.dim) = frames_[static_cast<size_t>(b.frame)].joint.lower;
  return lo;
}

Eigen::VectorXd Scene::qUpper() const {
  Eigen::VectorXd hi(numQ_);
  for (const auto& b : blocks_)
    hi.segment(b.start, b.dim) = frames_[static_cast<size_t>(b.frame)].joint.upper;
  return hi;
}

std::vector<std::string> Scene::qNames() const {
  static const char* freeNames[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  static const char* planarNames[] = {"x", "y", "phi"};
  std::vector<std::string> names(static_cast<size_t>(numQ_));
  for (const auto& b : blocks_) {
    const Joint& j = frames_[static_cast<size_t>(b.frame)].joint;
    for (int k = 0; k < b.dim; ++k) {
      std::string n = j.name;
      if (b.type == JointType::kFree) n += std::string(".") + freeNames[k];
      if (b.type == JointType::kPlanar) n += std::string(".") + planarNames[k];
      names[static_cast<size_t>(b.start + k)] = n;
    }
  }
  return names;
}

bool Scene::isAncestor(int ancestor, int f) const {
  for (int g = f; g >= 0; g = frames_[static_cast<size_t>(g)].parent)
    if (g == ancestor) return true;
  return false;
}

int Scene::bodyRoot(int f) const {
  int g = f;
  while (true) {
    const Frame& fr = frames_.at(static_cast<size_t>(g));
    if (fr.parent < 0 || fr.joint.type != JointType::kFixed) return g;
    g = fr.parent;
  }
}

bool Scene::collisionPairActive(int a, int b) const {
  if (a == b) return false;
  const Frame& fa = frames_.at(static_cast<size_t>(a));
  const Frame& fb = frames_.at(static_cast<size_t>(b));
  if (!fa.shape.hasGeometry() || !fb.shape.hasGeometry() || !fa.collides || !fb.collides)
    return false;
  int ra = bodyRoot(a), rb = bodyRoot(b);
  if (ra == rb) return false;
  int pa = frames_[static_cast<size_t>(ra)].parent, pb = frames_[static_cast<size_t>(rb)].parent;
  if (pa >= 0 && bodyRoot(pa) == rb) return false;
  if (pb >= 0 && bodyRoot(pb) == ra) return false;
  std::pair<int, int> key(std::min(ra, rb), std::max(ra, rb));
  return std::find(excluded_.begin(), excluded_.end(), key) == excluded_.end();
}

void Scene::excludeCollision(int a, int b) {
  int ra = bodyRoot(a), rb = bodyRoot(b);
  std::pair<int, int> key(std::min(ra, rb), std::max(ra, rb));
  if (std::find(excluded_.begin(), excluded_.end(), key) == excluded_.end())
    excluded_.push_back(key);
}

void Scene::reattach(int i, int parent, const Pose& origin, const Joint& joint, const Pose& post,
                     const Eigen::VectorXd& q0) {
  if (i < 0 || i >= numFrames())
    throw std::invalid_argument("reattach: no frame " + std::to_string(i));
  Frame& f = frames_[static_cast<size_t>(i)];
  if (parent < -1 || parent >= numFrames())
    throw std::invalid_argument("reattach '" + f.name + "': invalid parent index");
  if (parent >= 0 && isAncestor(i, parent))
    throw std::invalid_argument("cannot attach '" + f.name + "' to '" +
                                frames_[static_cast<size_t>(parent)].name + "': that frame is '" +
                                f.name + "' itself or below it");
  Joint j = joint;
  if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) j.axis.normalize();
  normaliseLimits(j);
  if (q0.size() != j.dim())
    throw std::invalid_argument("reattach '" + f.name + "': joint has " + std::to_string(j.dim()) +
                                " q entries, got " + std::to_string(q0.size()));
  std::vector<Eigen::VectorXd> values = jointValues();
  values[static_cast<size_t>(i)] = q0;
  f.parent = parent;
  f.origin = origin;
  f.joint = j;
  f.post = post;
  rebuild(values);
}

std::vector<Eigen::VectorXd> Scene::jointValues() const {
  std::vector<Eigen::VectorXd> values(frames_.size());
  for (size_t i = 0; i < frames_.size(); ++i) {
    int s = qStart_.empty() ? -1 : qStart_[i];
    values[i] = s < 0 ? Eigen::VectorXd() : Eigen::VectorXd(q0_.segment(s, frames_[i].joint.dim()));
  }
  return values;
}

void Scene::rebuild(const std::vector<Eigen::VectorXd>& jointQ0) {
  const size_t n = frames_.size();
  blocks_.clear();
  qStart_.assign(n, -1);
  numQ_ = 0;
  for (size_t i = 0; i < n; ++i) {
    int d = frames_[i].joint.dim();
    if (d == 0) continue;
    qStart_[i] = numQ_;
    blocks_.push_back(
        {static_cast<int>(i), frames_[i].joint.type, numQ_, d, frames_[i].joint.generation});
    numQ_ += d;
  }
  q0_.resize(numQ_);
  for (size_t i = 0; i < n; ++i)
    if (qStart_[i] >= 0) q0_.segment(qStart_[i], frames_[i].joint.dim()) = jointQ0[i];

  std::vector<std::vector<int>> children(n);
  std::vector<int> roots;
  for (size_t i = 0; i < n; ++i) {
    if (frames_[i].parent < 0)
      roots.push_back(static_cast<int>(i));
    else
      children[static_cast<size_t>(frames_[i].parent)].push_back(static_cast<int>(i));
  }
  order_.clear();
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    int f = stack.back();
    stack.pop_back();
    order_.push_back(f);
    const auto& ch = children[static_cast<size_t>(f)];
    for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(*it);
  }

  dofs_.assign(n, {});
  for (int f : order_) {
    const Frame& fr = frames_[static_cast<size_t>(f)];
    std::vector<int> d =
        fr.parent >= 0 ? dofs_[static_cast<size_t>(fr.parent)] : std::vector<int>();
    for (int k = 0; k < fr.joint.dim(); ++k) d.push_back(qStart_[static_cast<size_t>(f)] + k);
    std::sort(d.begin(), d.end());
    dofs_[static_cast<size_t>(f)] = std::move(d);
  }
}

}  // namespace corvid::geometry
