#include "geometry/kinematics_hessian.hpp"

#include <Eigen/Geometry>
#include <vector>

namespace corvid::geometry {

namespace {

Eigen::Quaterniond quat(const Eigen::Vector4d& v) { return Eigen::Quaterniond(v[0], v[1], v[2], v[3]); }
Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()); }
Eigen::Quaterniond pure(const Eigen::Vector3d& v) { return Eigen::Quaterniond(0, v.x(), v.y(), v.z()); }

/// One q entry on the chain of a frame, root first. quatEntry >= 0 marks entry quatEntry of
/// the quaternion of the free joint of frame `frame`.
struct ChainDof {
  int q = 0;
  int frame = -1;
  int quatEntry = -1;
};

std::vector<ChainDof> chainOf(const Scene& sc, int f) {
  std::vector<int> anc;
  for (int g = f; g >= 0; g = sc.frame(g).parent) anc.push_back(g);
  std::vector<ChainDof> out;
  for (auto it = anc.rbegin(); it != anc.rend(); ++it) {
    const int s = sc.qStart(*it);
    if (s < 0) continue;
    const Joint& j = sc.frame(*it).joint;
    for (int k = 0; k < j.dim(); ++k)
      out.push_back({s + k, *it, j.type == JointType::kFree && k >= 3 ? k - 3 : -1});
  }
  return out;
}

/// The free joint of frame g at the state: the rotation its parent side has (R_in), the
/// normalised quaternion u_hat, the joint's output origin, and first and second derivatives
/// of u_hat = u/|u| with respect to the raw entries.
struct FreeJoint {
  Eigen::Quaterniond in, uHat;
  Eigen::Vector3d origin;
  Eigen::Quaterniond d1[4];
  Eigen::Quaterniond d2[4][4];

  FreeJoint(const SceneState& s, int g) {
    const Scene& sc = s.scene();
    const Frame& fr = sc.frame(g);
    const Pose base = fr.parent >= 0 ? s.pose(fr.parent) * fr.origin : fr.origin;
    const int q0 = sc.qStart(g);
    const Eigen::Vector4d u = s.q().segment<4>(q0 + 3);
    const double n = u.norm(), n3 = n * n * n, n5 = n3 * n * n;
    in = base.rot;
    uHat = quat(u / n);
    origin = base.pos + base.rot * Eigen::Vector3d(s.q().segment<3>(q0));
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d d = -u * u[k] / n3;
      d[k] += 1.0 / n;
      d1[k] = quat(d);
      for (int l = 0; l < 4; ++l) {
        Eigen::Vector4d e = 3.0 * u * u[k] * u[l] / n5;
        e[k] -= u[l] / n3;
        e[l] -= u[k] / n3;
        if (k == l) e -= u / n3;
        d2[k][l] = quat(e);
      }
    }
  }

  /// d2 (R(u_hat) l) / du_k du_l for the vector l in the joint's output coordinates.
  Eigen::Vector3d rotated2(const Eigen::Vector3d& l, int k, int m) const {
    const Eigen::Quaterniond L = pure(l);
    const Eigen::Quaterniond a = d2[k][m] * L * uHat.conjugate();
    const Eigen::Quaterniond b = uHat * L * d2[k][m].conjugate();
    const Eigen::Quaterniond c = d1[k] * L * d1[m].conjugate();
    const Eigen::Quaterniond d = d1[m] * L * d1[k].conjugate();
    return a.vec() + b.vec() + c.vec() + d.vec();
  }
};

void addPair(Eigen::Ref<Eigen::MatrixXd> H, int qi, int qj, double h) {
  H(qi, qj) += h;
  if (qi != qj) H(qj, qi) += h;
}

/// Shared by points and vectors: Jv holds the first derivatives (3 x n) of the attached
/// world quantity, rel(g) its value relative to free joint g's output origin (the vector
/// itself for a body-fixed vector).
template <class Rel>
void addAttachedHessian(const SceneState& s, int f, const Eigen::MatrixXd& Jv,
                        const Eigen::Vector3d& lam, Rel rel, Eigen::Ref<Eigen::MatrixXd> H) {
  const std::vector<ChainDof> chain = chainOf(s.scene(), f);
  Eigen::MatrixXd W;
  s.jacobianAngular(f, W);
  for (size_t a = 0; a < chain.size(); ++a) {
    const ChainDof& i = chain[a];
    const Eigen::Vector3d la = lam.cross(Eigen::Vector3d(W.col(i.q)));
    for (size_t b = a; b < chain.size(); ++b) {
      const ChainDof& j = chain[b];
      if (i.quatEntry >= 0 && j.frame == i.frame) continue;
      addPair(H, i.q, j.q, la.dot(Jv.col(j.q)));
    }
  }
  for (size_t a = 0; a < chain.size(); ++a) {
    if (chain[a].quatEntry != 0) continue;
    const FreeJoint fj(s, chain[a].frame);
    const Eigen::Quaterniond out = fj.in * fj.uHat;
    const Eigen::Vector3d l = out.conjugate() * rel(fj);
    const Eigen::Vector3d lamIn = fj.in.conjugate() * lam;
    for (int k = 0; k < 4; ++k)
      for (int m = k; m < 4; ++m)
        addPair(H, chain[a].q + k, chain[a].q + m, lamIn.dot(fj.rotated2(l, k, m)));
  }
}

}  // namespace

void addPointHessian(const SceneState& s, int f, const Eigen::Vector3d& worldPoint,
                     const Eigen::Vector3d& lam, Eigen::Ref<Eigen::MatrixXd> H) {
  Eigen::MatrixXd Jv;
  s.jacobianWorldPoint(f, worldPoint, Jv);
  addAttachedHessian(s, f, Jv, lam,
                     [&](const FreeJoint& fj) { return Eigen::Vector3d(worldPoint - fj.origin); }, H);
}

void addVectorHessian(const SceneState& s, int f, const Eigen::Vector3d& localVector,
                      const Eigen::Vector3d& lam, Eigen::Ref<Eigen::MatrixXd> H) {
  Eigen::MatrixXd Jv;
  s.jacobianVector(f, localVector, Jv);
  const Eigen::Vector3d v = s.rotation(f) * localVector;
  addAttachedHessian(s, f, Jv, lam, [&](const FreeJoint&) { return v; }, H);
}

void addQuaternionHessian(const SceneState& s, int f, const Eigen::Vector4d& lam,
                          Eigen::Ref<Eigen::MatrixXd> H) {
  const std::vector<ChainDof> chain = chainOf(s.scene(), f);
  Eigen::MatrixXd W, Jq;
  s.jacobianAngular(f, W);
  s.jacobianQuaternion(f, Jq);
  for (size_t a = 0; a < chain.size(); ++a) {
    const ChainDof& i = chain[a];
    const Eigen::Quaterniond wi = pure(0.5 * Eigen::Vector3d(W.col(i.q)));
    for (size_t b = a; b < chain.size(); ++b) {
      const ChainDof& j = chain[b];
      if (i.quatEntry >= 0 && j.frame == i.frame) continue;
      const Eigen::Vector4d jq = Jq.col(j.q);
      addPair(H, i.q, j.q, lam.dot(wxyz(wi * quat(jq))));
    }
  }
  const Eigen::Quaterniond r = s.pose(f).rot;
  for (size_t a = 0; a < chain.size(); ++a) {
    if (chain[a].quatEntry != 0) continue;
    const FreeJoint fj(s, chain[a].frame);
    const Eigen::Quaterniond rest = (fj.in * fj.uHat).conjugate() * r;
    for (int k = 0; k < 4; ++k)
      for (int m = k; m < 4; ++m)
        addPair(H, chain[a].q + k, chain[a].q + m, lam.dot(wxyz(fj.in * fj.d2[k][m] * rest)));
  }
}

void addRelativePositionHessian(const SceneState& s, int a, int b, const Eigen::Vector3d& lam,
                                Eigen::Ref<Eigen::MatrixXd> H, const Eigen::Vector3d& localB) {
  const Eigen::Vector3d pb = s.position(b, localB), pa = s.pose(a).pos;
  const Eigen::Vector3d x = pb - pa;
  const Eigen::Vector3d m = s.rotation(a) * lam;
  addVectorHessian(s, a, lam, x, H);
  addPointHessian(s, b, pb, m, H);
  addPointHessian(s, a, pa, -m, H);
  Eigen::MatrixXd Jm, Jb, Ja;
  s.jacobianVector(a, lam, Jm);
  s.jacobianWorldPoint(b, pb, Jb);
  s.jacobianWorldPoint(a, pa, Ja);
  const Eigen::MatrixXd Jx = Jb - Ja;
  const Eigen::MatrixXd C = Jm.transpose() * Jx;
  H += C + C.transpose();
}

}  // namespace corvid::geometry
