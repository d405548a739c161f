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

}  // namespace

WitnessCase addDistanceHessian(const geometry::SceneState& s, int a, int b,
                               const DistanceResult& r, double w, Eigen::Ref<Eigen::MatrixXd> H,
                               bool addPiece) {
  if (r.coresOverlap) return WitnessCase::kUnsupported;
  const geometry::Shape& sa = s.scene().frame(a).shape;
  const geometry::Shape& sb = s.scene().frame(b).shape;
  const Eigen::Vector3d& n = r.normal;
  const Eigen::Vector3d ca = r.pointA + sa.radius * n, cb = r.pointB - sb.radius * n;
  const double rho = (ca - cb).norm();
  if (!(rho > 1e-9)) return WitnessCase::kUnsupported;
  std::vector<Eigen::Vector3d> da, db;
  if (!featureDirections(sa, s.rotation(a), s.pose(a).pos, ca, da) ||
      !featureDirections(sb, s.rotation(b), s.pose(b).pos, cb, db))
    return WitnessCase::kUnsupported;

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
  if (r.coresOverlap) return false;
  const geometry::Shape& sa = s.scene().frame(a).shape;
  const geometry::Shape& sb = s.scene().frame(b).shape;
  const Eigen::Vector3d& n = r.normal;
  const Eigen::Vector3d ca = r.pointA + sa.radius * n, cb = r.pointB - sb.radius * n;
  const double rho = (ca - cb).norm();
  if (!(rho > 1e-9)) return false;
  std::vector<Eigen::Vector3d> da, db;
  if (!featureDirections(sa, s.rotation(a), s.pose(a).pos, ca, da) ||
      !featureDirections(sb, s.rotation(b), s.pose(b).pos, cb, db))
    return false;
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
  if (r.coresOverlap) return false;
  const geometry::Shape& sa = s.scene().frame(a).shape;
  const geometry::Shape& sb = s.scene().frame(b).shape;
  const Eigen::Vector3d& n = r.normal;
  const Eigen::Vector3d ca = r.pointA + sa.radius * n, cb = r.pointB - sb.radius * n;
  const double rho = (ca - cb).norm();
  if (!(rho > 1e-9)) return false;
  std::vector<Eigen::Vector3d> da, db;
  if (!featureDirections(sa, s.rotation(a), s.pose(a).pos, ca, da) ||
      !featureDirections(sb, s.rotation(b), s.pose(b).pos, cb, db))
    return false;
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
  s.jacobianWorldPoint(a, ca, Ja);
  s.jacobianWorldPoint(b, cb, Jb);
  const Eigen::Matrix3d nn = n * n.transpose();
  if (M.cols() == 0) {
    Jn = (Eigen::Matrix3d::Identity() - nn) * (Ja - Jb) / rho;
    return true;
  }
  const Eigen::MatrixXd MtM = M.transpose() * M;
  const Eigen::Matrix3d P =
      Eigen::Matrix3d::Identity() - M * MtM.ldlt().solve(M.transpose()) - nn;
  Jn = P * (Ja - Jb) / rho;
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
