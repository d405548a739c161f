#pragma once
/// @file
/// Exact second derivative of the signed distance of two sphere-swept shapes with respect
/// to q, from the features (vertex, edge, face) of the two cores that carry the witness
/// points.
///
/// Locally the core distance is the distance between the affine hulls of the two witness
/// features, rho(q) = min_z |c_a(q) + E_a(q) s - c_b(q) - E_b(q) t|, z = (s, t), with c the
/// witness points and E the features' directions, all rigidly attached to their bodies. Its
/// Hessian is that of a minimum value function (envelope theorem):
///   d2 rho = Jd^T (I - n n^T) Jd / rho + n^T (d2 c_a - d2 c_b) - G^T (M^T M)^-1 G / rho,
/// Jd = J(c_a) - J(c_b), M = [E_a, -E_b], G_k = rho n^T dM_k/dq + M_k^T Jd. Vertex-vertex
/// (spheres, capsule ends, box corners) has no G term. Exact for vertex-vertex,
/// vertex-edge, vertex-face, edge-edge (skew). Where the witness set is not unique
/// (parallel edge-edge, edge-face, face-face) the distance is the lower envelope of smooth
/// pieces and has no Hessian; the function then drops the features of one side (keeps the
/// higher-dimensional one, B's on a tie) and returns the exact Hessian of the piece through
/// the reported witness point, a smooth upper bound that touches the distance at q.

#include <Eigen/Core>

#include "collision/signed_distance.hpp"

namespace corvid::collision {

/// Which case addDistanceHessian used.
enum class WitnessCase {
  kExact,       ///< unique witness features: the exact Hessian
  kPiece,       ///< non-unique witness set: the Hessian of the piece through the witness
  kUnsupported  ///< cores overlap or touch, a cylinder or mesh core: nothing added
};

/// H += w * d2 (signed distance of frames a, b) / dq2 (H: scene.numQ() square). `r` must
/// be frameDistance(s, a, b) at the state. Returns kUnsupported (H untouched) where no
/// exact form is available; the caller then needs another curvature. With
/// `addPiece` false a kPiece case is only reported (H untouched).
WitnessCase addDistanceHessian(const geometry::SceneState& s, int a, int b,
                               const DistanceResult& r, double w, Eigen::Ref<Eigen::MatrixXd> H,
                               bool addPiece = true);

/// The contact normal n (from B to A, DistanceResult::normal) where it is smooth in closed
/// form: for a vertex-vertex witness n = (c_a - c_b) / |c_a - c_b|, for a vertex-face one
/// the face's normal, fixed on its body. Jn = dn/dq (3 x numQ) and H += w * d2 (mu . n)/dq2.
/// Returns false (Jn, H untouched) for other witnesses (edges, parallel features),
/// overlapping or touching cores, cylinder or mesh cores.
bool addNormalHessian(const geometry::SceneState& s, int a, int b, const DistanceResult& r,
                      const Eigen::Vector3d& mu, double w, Eigen::Ref<Eigen::MatrixXd> H,
                      Eigen::MatrixXd& Jn);

/// Jn = dn/dq (3 x numQ) of the contact normal in closed form, for every witness of
/// sphere, capsule and box cores. Locally n is the unit normal between the affine hulls of
/// the two witness features: with Delta = c_a - c_b = rho n, the features' directions M
/// (as in addDistanceHessian) and P the projector onto the complement of their span,
///   dn = (P - n n^T) Jd / rho - M (M^T M)^-1 G,   G_k = n^T dM_k/dq,   Jd = J(c_a) - J(c_b).
/// Parallel features (no unique witness pair) use the piece through the reported witness,
/// as addDistanceHessian does. Returns false (Jn untouched) for overlapping or touching
/// cores and for cylinder or mesh cores; the caller then needs another derivative.
bool contactNormalJacobian(const geometry::SceneState& s, int a, int b, const DistanceResult& r,
                           Eigen::MatrixXd& Jn);

}  // namespace corvid::collision
