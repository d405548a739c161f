#include "collision/distance_hessian.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "geometry/kinematics_hessian.hpp"

namespace corvid::collision {

namespace {

/// Directions (shape coordinates) of the core feature that holds the core point `c`
/// (world): none for a vertex, one for an edge, two for a face. False when the point is
/// interior or the core is curved (cylinder) or a mesh.
bool featureDirections(const geometry::Shape& sh, const Eigen::Matrix3d& R,
                       const Eigen::Vector3d& pos, const Eigen::Vector3d& c,
                       std::vector<Eigen::Vector3d>& dirs) {
  dirs.clear();
  const Eigen::Vector3d l = R.transpose() * (c - pos);
  const Eigen::Vector3d h = sh.coreHalfExtents();
  switch (sh.type) {
    case geometry::ShapeType::kSphere:
      return true;
    case geometry::ShapeType::kCapsule:
      if (std::abs(l.z()) < h.z() - 1e-9 * (1.0 + h.z())) dirs.push_back(Eigen::Vector3d::UnitZ());
      return true;
    case geometry::ShapeType::kSsBox:
      for (int i = 0; i < 3; ++i)
        if (std::abs(l[i]) < h[i] - 1e-9 * (1.0 + h[i])) dirs.push_back(Eigen::Vector3d::Unit(i));
      return dirs.size() < 3;
    default:
      return false;
  }
}

/// The witness of separated cores in closed form: the core points carrying the witness,
/// their distance and the directions of the features that hold them (featureDirections).
struct Witness {
  Eigen::Vector3d ca, cb;
  double rho = 0;
  std::vector<Eigen::Vector3d> da, db;
};

/// False for overlapping or touching cores and for cores featureDirections does not cover.
bool witnessOf(const geometry::SceneState& s, int a, int b, const DistanceResult& r, Witness& w) {
  if (r.coresOverlap) return false;
  const geometry::Shape& sa = s.scene().frame(a).shape;
  const geometry::Shape& sb = s.scene().frame(b).shape;
  w.ca = r.pointA + sa.radius * r.normal;
  w.cb = r.pointB - sb.radius * r.normal;
  w.rho = (w.ca - w.cb).norm();
  return w.rho > 1e-9 && featureDirections(sa, s.rotation(a), s.pose(a).pos, w.ca, w.da) &&
         featureDirections(sb, s.rotation(b), s.pose(b).pos, w.cb, w.db);
}

}  // namespace

WitnessCase addDistanceHessian(const geometry::SceneState& s, int a, int b,
                               const DistanceResult& r, double w, Eigen::Ref<Eigen::MatrixXd> H,
                               bool addPiece) {
  Witness wt;
  if (!witnessOf(s, a, b, r, wt)) return WitnessCase::kUnsupported;
  const Eigen::Vector3d& n = r.normal;
  const Eigen::Vector3d &ca = wt.ca, &cb = wt.cb;
  const double rho = wt.rho;
  std::vector<Eigen::Vector3d> &da = wt.da, &db = wt.db;

  WitnessCase kase = WitnessCase::kExact;
  auto assemble = [&](Eigen::MatrixXd& M) {
    M.resize(3, static_cast<int>(da.size() + db.size()));
    int k = 0;
    for (const auto& e : da) M.col(k++) = s.rotation(a) * e;
    for (const auto& e : db) M.col(k++) = -(s.rotation(b) * e);
  };
  Eigen::MatrixXd M;
  assemble(M);
  // Parallel features: the witness set is a segment or a patch. Keep one side's feature
  // (the higher-dimensional one) and treat the other witness as a fixed material point.
  const bool degenerate =
      M.cols() >= 3 || (M.cols() == 2 && (M.transpose() * M).determinant() < 1e-8);
  if (degenerate) {
    kase = WitnessCase::kPiece;
    if (!addPiece) return kase;
    if (da.size() > db.size())
      db.clear();
    else
      da.clear();
    assemble(M);
  }

  const int nq = s.scene().numQ();
  Eigen::MatrixXd Ja, Jb;
  s.jacobianWorldPoint(a, ca, Ja);
  s.jacobianWorldPoint(b, cb, Jb);
  const Eigen::MatrixXd Jd = Ja - Jb;
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  Eigen::MatrixXd Hd = Jd.transpose() * P * Jd / rho;
  geometry::addPointHessian(s, a, ca, n, Hd);
  geometry::addPointHessian(s, b, cb, -n, Hd);
  if (M.cols() > 0) {
    Eigen::MatrixXd G(M.cols(), nq), Je;
    int k = 0;
    for (const auto& e : da) {
      s.jacobianVector(a, e, Je);
      G.row(k) = rho * n.transpose() * Je + M.col(k).transpose() * Jd;
      ++k;
    }
    for (const auto& e : db) {
      s.jacobianVector(b, e, Je);
      G.row(k) = -rho * n.transpose() * Je + M.col(k).transpose() * Jd;
      ++k;
    }
    const Eigen::MatrixXd MtM = M.transpose() * M;
    Hd -= G.transpose() * MtM.ldlt().solve(G) / rho;
  }
  H += w * Hd;
  return kase;
}

bool addNormalHessian(const geometry::SceneState& s, int a, int b, const DistanceResult& r,
                      const Eigen::Vector3d& mu, double w, Eigen::Ref<Eigen::MatrixXd> H,
                      Eigen::MatrixXd& Jn) {
  Witness wt;
  if (!witnessOf(s, a, b, r, wt)) return false;
  const Eigen::Vector3d& n = r.normal;
  const Eigen::Vector3d &ca = wt.ca, &cb = wt.cb;
  const double rho = wt.rho;
  std::vector<Eigen::Vector3d> &da = wt.da, &db = wt.db;
  if (da.empty() && db.empty()) {
    Eigen::MatrixXd Ja, Jb;
    s.jacobianWorldPoint(a, ca, Ja);
    s.jacobianWorldPoint(b, cb, Jb);
    const Eigen::MatrixXd Jr = Ja - Jb;
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
    const Eigen::Vector3d pm = P * mu;
    const Eigen::Matrix3d Q =
        -(n.dot(mu) * P + pm * n.transpose() + n * pm.transpose()) / (rho * rho);
    Jn = P * Jr / rho;
    H += w * (Jr.transpose() * Q * Jr);
    geometry::addPointHessian(s, a, ca, w * pm / rho, H);
    geometry::addPointHessian(s, b, cb, -w * pm / rho, H);
    return true;
  }
  // Vertex on one side, face on the other: n is the face's normal, fixed on the face's body.
  const bool faceOnB = da.empty() && db.size() == 2, faceOnA = db.empty() && da.size() == 2;
  if (!faceOnA && !faceOnB) return false;
  const int f = faceOnB ? b : a;
  const Eigen::Vector3d local = s.rotation(f).transpose() * n;
  s.jacobianVector(f, local, Jn);
  geometry::addVectorHessian(s, f, local, w * mu, H);
  return true;
}

bool contactNormalJacobian(const geometry::SceneState& s, int a, int b, const DistanceResult& r,
                           Eigen::MatrixXd& Jn) {
  Witness wt;
  if (!witnessOf(s, a, b, r, wt)) return false;
  const Eigen::Vector3d& n = r.normal;
  std::vector<Eigen::Vector3d> &da = wt.da, &db = wt.db;
  auto columns = [&]() { return static_cast<int>(da.size() + db.size()); };
  auto assemble = [&](Eigen::Matrix3Xd& M) {
    M.resize(3, columns());
    int k = 0;
    for (const auto& e : da) M.col(k++) = s.rotation(a) * e;
    for (const auto& e : db) M.col(k++) = -(s.rotation(b) * e);
  };
  Eigen::Matrix3Xd M;
  assemble(M);
  if (M.cols() >= 3 || (M.cols() == 2 && (M.transpose() * M).determinant() < 1e-8)) {
    if (da.size() > db.size())
      db.clear();
    else
      da.clear();
    assemble(M);
  }
  Eigen::MatrixXd Ja, Jb;
  s.jacobianWorldPoint(a, wt.ca, Ja);
  s.jacobianWorldPoint(b, wt.cb, Jb);
  const Eigen::Matrix3d nn = n * n.transpose();
  if (M.cols() == 0) {
    Jn = (Eigen::Matrix3d::Identity() - nn) * (Ja - Jb) / wt.rho;
    return true;
  }
  const Eigen::MatrixXd MtM = M.transpose() * M;
  const Eigen::Matrix3d P =
      Eigen::Matrix3d::Identity() - M * MtM.ldlt().solve(M.transpose()) - nn;
  Jn = P * (Ja - Jb) / wt.rho;
  Eigen::MatrixXd G(M.cols(), s.scene().numQ()), Je;
  int k = 0;
  for (const auto& e : da) {
    s.jacobianVector(a, e, Je);
    G.row(k++) = n.transpose() * Je;
  }
  for (const auto& e : db) {
    s.jacobianVector(b, e, Je);
    G.row(k++) = -n.transpose() * Je;
  }
  Jn -= M * MtM.ldlt().solve(G);
  return true;
}

}  // namespace corvid::collision
