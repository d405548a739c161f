#include "pathopt/path_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace corvid::pathopt::internal {

using geometry::JointType;
using geometry::KinematicSwitch;
using geometry::Pose;
using geometry::Scene;

double restingHeight(const Scene& scene, int support, int object) {
  return 0.5 * (scene.frame(support).shape.size.z() + scene.frame(object).shape.size.z());
}

std::string modeString(const Scene& scene, const FrameMode& m) {
  const std::string parent = m.parent < 0 ? "world" : scene.frame(m.parent).name;
  switch (m.kind) {
    case ModeKind::kNone: return "";
    case ModeKind::kStable: return "stable:" + parent;
    case ModeKind::kFree: return "free";
    case ModeKind::kSlide: return "slide:" + parent;
    case ModeKind::kPush: return "push:" + parent;
  }
  return "";
}

namespace {

int frameOf(const Scene& scene, const std::string& name, int step, const char* what) {
  const int f = scene.find(name);
  if (f < 0)
    throw std::invalid_argument("skeleton step " + std::to_string(step + 1) + ": " + what +
                                " names '" + name + "', which is not a scene frame");
  return f;
}

void expectArity(const ModeEffect& e, size_t n, int step) {
  if (e.frames.size() != n)
    throw std::invalid_argument("skeleton step " + std::to_string(step + 1) + ": (" +
                                predicateName(e.predicate) + " ...) takes " + std::to_string(n) +
                                " frames, got " + std::to_string(e.frames.size()));
}

KinematicSwitch planarOn(const Scene& scene, int support, int object) {
  KinematicSwitch sw;
  sw.frame = scene.frame(object).name;
  sw.parent = scene.frame(support).name;
  sw.type = JointType::kPlanar;
  sw.origin = Pose::translation(0, 0, restingHeight(scene, support, object));
  sw.post = Pose::identity();
  return sw;
}

}  // namespace

SkeletonModel buildSkeletonModel(const Scene& scene, const Skeleton& skeleton) {
  SkeletonModel m;
  m.base = &scene;
  m.numSteps = static_cast<int>(skeleton.steps.size());
  const int nf = scene.numFrames();

  std::vector<FrameMode> modes(nf);
  for (int f = 0; f < nf; ++f) {
    const auto& fr = scene.frame(f);
    if (fr.hasRole(geometry::kRoleObject) && !fr.hasRole(geometry::kRoleRobot))
      modes[f] = {ModeKind::kStable, fr.parent, fr.joint.generation, 0, -1};
  }
  for (const auto& b : scene.jointBlocks()) {
    if (scene.frame(b.frame).hasRole(geometry::kRoleRobot)) {
      m.robotFrames.push_back(b.frame);
      for (int i = 0; i < b.dim; ++i) m.robotQ.push_back(b.start + i);
    }
  }
  m.configs.push_back(scene);
  m.configQ0.push_back(scene.q0());
  m.modes.push_back(modes);

  for (int j = 0; j < m.numSteps; ++j) {
    const SkeletonStep& step = skeleton.steps[j];
    std::vector<KinematicSwitch> switches;
    std::vector<int> switched;
    std::vector<ConstraintEffect> cons;
    // A push ends when the next action switches: the pushed object then rests where it is.
    for (auto& fm : modes)
      if (fm.kind == ModeKind::kPush) {
        fm.kind = ModeKind::kStable;
        fm.pusher = -1;
      }
    for (const ModeEffect& e : step.effects) {
      switch (e.predicate) {
        case Predicate::kStaFree: {
          expectArity(e, 2, j);
          const int p = frameOf(scene, e.frames[0], j, "staFree");
          const int c = frameOf(scene, e.frames[1], j, "staFree");
          KinematicSwitch sw;
          sw.frame = e.frames[1];
          sw.parent = e.frames[0];
          sw.type = JointType::kFree;
          switches.push_back(sw);
          switched.push_back(c);
          modes[c] = {ModeKind::kStable, p, 0, j + 1, -1};
          break;
        }
        case Predicate::kStaOn:
        case Predicate::kDynOn: {
          expectArity(e, 2, j);
          const int s = frameOf(scene, e.frames[0], j, predicateName(e.predicate));
          const int c = frameOf(scene, e.frames[1], j, predicateName(e.predicate));
          switches.push_back(planarOn(scene, s, c));
          switched.push_back(c);
          modes[c] = {e.predicate == Predicate::kStaOn ? ModeKind::kStable : ModeKind::kSlide, s,
                      0, j + 1, -1};
          break;
        }
        case Predicate::kDynFree: {
          expectArity(e, 1, j);
          const int c = frameOf(scene, e.frames[0], j, "dynFree");
          KinematicSwitch sw;
          sw.frame = e.frames[0];
          sw.parent = "world";
          sw.type = JointType::kFree;
          switches.push_back(sw);
          switched.push_back(c);
          modes[c] = {ModeKind::kFree, -1, 0, j + 1, -1};
          break;
        }
        case Predicate::kPush: {
          expectArity(e, 3, j);
          const int x = frameOf(scene, e.frames[0], j, "push");
          const int y = frameOf(scene, e.frames[1], j, "push");
          const int z = frameOf(scene, e.frames[2], j, "push");
          switches.push_back(planarOn(scene, z, y));
          switched.push_back(y);
          modes[y] = {ModeKind::kPush, z, 0, j + 1, x};
          break;
        }
        case Predicate::kTouch:
        case Predicate::kImpulse:
        case Predicate::kInside:
        case Predicate::kAbove: {
          expectArity(e, 2, j);
          ConstraintEffect c{e.predicate, {}, e.persistent, j};
          for (const auto& n : e.frames) c.frames.push_back(frameOf(scene, n, j, predicateName(e.predicate)));
          if (c.frames[0] == c.frames[1])
            throw std::invalid_argument("skeleton step " + std::to_string(j + 1) + ": (" +
                                        predicateName(e.predicate) + ") of a frame with itself");
          for (int f : c.frames)
            if ((e.predicate != Predicate::kInside || f == c.frames[1]) &&
                !scene.frame(f).shape.hasGeometry())
              throw std::invalid_argument("skeleton step " + std::to_string(j + 1) + ": (" +
                                          predicateName(e.predicate) + ") needs a shape on '" +
                                          scene.frame(f).name + "'");
          cons.push_back(c);
          break;
        }
      }
    }
    geometry::Configuration next;
    try {
      next = geometry::applySwitches(m.configs.back(), m.configQ0.back(), switches);
    } catch (const std::exception& ex) {
      throw std::invalid_argument("skeleton step " + std::to_string(j + 1) + " (" + step.action +
                                  "): " + ex.what());
    }
    for (int c : switched) modes[c].generation = next.scene.frame(c).joint.generation;
    m.configs.push_back(std::move(next.scene));
    m.configQ0.push_back(std::move(next.q));
    m.modes.push_back(modes);
    m.switchedFrames.push_back(switched);
    m.constraints.push_back(cons);
  }
  for (size_t e = 1; e < m.configs.size(); ++e)
    for (int f : m.robotFrames)
      if (m.configs[e].qStart(f) != m.configs[0].qStart(f))
        throw std::invalid_argument("robot joint layout changed by a switch");
  return m;
}

SliceLayout buildSliceLayout(const SkeletonModel& model, BoundLevel level,
                             const PathOptions& o) {
  SliceLayout L;
  L.level = level;
  const int K = model.numSteps;
  const double tau = o.phaseDuration;
  const double gap = o.switchGapFraction * tau;
  L.switchSlice.assign(K, -1);
  if (level == BoundLevel::kPath) {
    const int S = o.slicesPerPhase;
    const int tail = std::max(2, S / 2);
    L.numSlices = S * K + tail;
    L.dt = tau / S;
    for (int t = 0; t < L.numSlices; ++t) {
      int e = 0;
      for (int j = 0; j < K; ++j)
        if (S * (j + 1) - 1 <= t) e = j + 1;
      L.epoch.push_back(e);
      L.time.push_back((t + 1) * L.dt);
    }
    for (int j = 0; j < K; ++j) L.switchSlice[j] = S * (j + 1) - 1;
  } else if (level == BoundLevel::kSequence) {
    L.numSlices = 2 * K;
    for (int j = 0; j < K; ++j) {
      L.epoch.push_back(j);
      L.time.push_back((j + 1) * tau - 0.5 * gap);
      L.epoch.push_back(j + 1);
      L.time.push_back((j + 1) * tau + 0.5 * gap);
      L.switchSlice[j] = 2 * j + 1;
    }
  } else {
    L.numSlices = 2;
    L.epoch = {K - 1, K};
    L.time = {K * tau - 0.5 * gap, K * tau + 0.5 * gap};
    L.switchSlice[K - 1] = 1;
  }
  int off = 0;
  for (int t = 0; t < L.numSlices; ++t) {
    L.varOffset.push_back(off);
    off += model.configs[L.epoch[t]].numQ();
  }
  L.numSliceVars = off;
  return L;
}

}  // namespace corvid::pathopt::internal
