#include "geometry/scene_state.hpp"

#include <stdexcept>
#include <string>

namespace corvid::geometry {

namespace {

/// Angular velocity (parent coordinates) of the rotation R(u/|u|) per unit change of the raw
/// quaternion entry k, u = (w, x, y, z): omega = 2 Im(du_hat (x) u_hat*).
Eigen::Vector3d quaternionEntryOmega(const Eigen::Vector4d& uHat, double norm, int k) {
  Eigen::Vector4d du = -uHat(k) * uHat;
  du(k) += 1.0;
  du /= norm;
  Eigen::Vector3d uv = uHat.tail<3>(), dv = du.tail<3>();
  return 2.0 * (uHat(0) * dv - du(0) * uv - dv.cross(uv));
}

}  // namespace

SceneState::SceneState(const Scene& scene) : scene_(&scene) { setQ(scene.q0()); }

void SceneState::setQ(const Eigen::VectorXd& q) {
  const Scene& sc = *scene_;
  if (q.size() != sc.numQ())
    throw std::invalid_argument("SceneState::setQ: q has size " + std::to_string(q.size()) +
                                ", the scene has " + std::to_string(sc.numQ()) + " q entries");
  q_ = q;
  const size_t n = static_cast<size_t>(sc.numFrames());
  world_.resize(n);
  rotW_.resize(n);
  axes_.resize(static_cast<size_t>(sc.numQ()));
  for (int f : sc.topologicalOrder()) {
    const Frame& fr = sc.frame(f);
    const Pose in = fr.parent >= 0 ? world_[static_cast<size_t>(fr.parent)] * fr.origin : fr.origin;
    Pose out = in;
    const int s = sc.qStart(f);
    switch (fr.joint.type) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute: {
        out.rot = in.rot * Eigen::Quaterniond(Eigen::AngleAxisd(q(s), fr.joint.axis));
        DofAxis& a = axes_[static_cast<size_t>(s)];
        a.axis = in.rot * fr.joint.axis;
        a.point = in.pos;
        a.isAngular = true;
        break;
      }
      case JointType::kPrismatic: {
        Eigen::Vector3d ax = in.rot * fr.joint.axis;
        out.pos = in.pos + q(s) * ax;
        axes_[static_cast<size_t>(s)] = {ax, Eigen::Vector3d::Zero(), false};
        break;
      }
      case JointType::kTransX: {
        Eigen::Vector3d ax = in.rot * Eigen::Vector3d::UnitX();
        out.pos = in.pos + q(s) * ax;
        axes_[static_cast<size_t>(s)] = {ax, Eigen::Vector3d::Zero(), false};
        break;
      }
      case JointType::kPlanar: {
        Eigen::Matrix3d R = in.rot.toRotationMatrix();
        out.pos = in.pos + q(s) * R.col(0) + q(s + 1) * R.col(1);
        out.rot =
            in.rot * Eigen::Quaterniond(Eigen::AngleAxisd(q(s + 2), Eigen::Vector3d::UnitZ()));
        axes_[static_cast<size_t>(s)] = {R.col(0), Eigen::Vector3d::Zero(), false};
        axes_[static_cast<size_t>(s + 1)] = {R.col(1), Eigen::Vector3d::Zero(), false};
        axes_[static_cast<size_t>(s + 2)] = {R.col(2), out.pos, true};
        break;
      }
      case JointType::kFree: {
        Eigen::Matrix3d R = in.rot.toRotationMatrix();
        out.pos = in.pos + R * q.segment<3>(s);
        Eigen::Vector4d u = q.segment<4>(s + 3);
        const double norm = u.norm();
        if (!(norm > 1e-9))
          throw std::invalid_argument("free joint of '" + fr.name +
                                      "': quaternion entries are zero");
        Eigen::Vector4d uHat = u / norm;
        out.rot = in.rot * Eigen::Quaterniond(uHat(0), uHat(1), uHat(2), uHat(3));
        for (int k = 0; k < 3; ++k)
          axes_[static_cast<size_t>(s + k)] = {R.col(k), Eigen::Vector3d::Zero(), false};
        for (int k = 0; k < 4; ++k)
          axes_[static_cast<size_t>(s + 3 + k)] = {R * quaternionEntryOmega(uHat, norm, k), out.pos,
                                                   true};
        break;
      }
    }
    world_[static_cast<size_t>(f)] = out * fr.post;
    world_[static_cast<size_t>(f)].rot.normalize();
    rotW_[static_cast<size_t>(f)] = world_[static_cast<size_t>(f)].rot.toRotationMatrix();
  }
}

Eigen::Vector3d SceneState::position(int f, const Eigen::Vector3d& local) const {
  return pose(f).pos + rotation(f) * local;
}

void SceneState::jacobianPosition(int f, const Eigen::Vector3d& local, Eigen::MatrixXd& J) const {
  jacobianWorldPoint(f, position(f, local), J);
}

void SceneState::jacobianWorldPoint(int f, const Eigen::Vector3d& p, Eigen::MatrixXd& J) const {
  J.setZero(3, scene_->numQ());
  for (int i : scene_->dofsOf(f)) {
    const DofAxis& a = axes_[static_cast<size_t>(i)];
    J.col(i) = a.isAngular ? Eigen::Vector3d(a.axis.cross(p - a.point)) : a.axis;
  }
}

void SceneState::jacobianAngular(int f, Eigen::MatrixXd& J) const {
  J.setZero(3, scene_->numQ());
  for (int i : scene_->dofsOf(f)) {
    const DofAxis& a = axes_[static_cast<size_t>(i)];
    if (a.isAngular) J.col(i) = a.axis;
  }
}

void SceneState::jacobianQuaternion(int f, Eigen::MatrixXd& J) const {
  J.setZero(4, scene_->numQ());
  const Eigen::Quaterniond& r = pose(f).rot;
  const Eigen::Vector3d v = r.vec();
  for (int i : scene_->dofsOf(f)) {
    const DofAxis& a = axes_[static_cast<size_t>(i)];
    if (!a.isAngular) continue;
    const Eigen::Vector3d& w = a.axis;
    J(0, i) = -0.5 * w.dot(v);
    J.block<3, 1>(1, i) = 0.5 * (r.w() * w + w.cross(v));
  }
}

void SceneState::jacobianRotation(int f, Eigen::MatrixXd& J) const {
  J.setZero(9, scene_->numQ());
  const Eigen::Matrix3d& R = rotation(f);
  for (int i : scene_->dofsOf(f)) {
    const DofAxis& a = axes_[static_cast<size_t>(i)];
    if (!a.isAngular) continue;
    for (int c = 0; c < 3; ++c) J.block<3, 1>(3 * c, i) = a.axis.cross(R.col(c));
  }
}

void SceneState::jacobianVector(int f, const Eigen::Vector3d& v, Eigen::MatrixXd& J) const {
  J.setZero(3, scene_->numQ());
  const Eigen::Vector3d vw = rotation(f) * v;
  for (int i : scene_->dofsOf(f)) {
    const DofAxis& a = axes_[static_cast<size_t>(i)];
    if (a.isAngular) J.col(i) = a.axis.cross(vw);
  }
}

Eigen::Vector3d SceneState::relativePosition(int a, int b, Eigen::MatrixXd* J,
                                             const Eigen::Vector3d& localB) const {
  const Eigen::Vector3d pb = position(b, localB);
  const Eigen::Vector3d x = pb - pose(a).pos;
  const Eigen::Matrix3d& Ra = rotation(a);
  if (J) {
    J->setZero(3, scene_->numQ());
    for (int i : scene_->dofsOf(b)) {
      const DofAxis& d = axes_[static_cast<size_t>(i)];
      J->col(i) += d.isAngular ? Eigen::Vector3d(d.axis.cross(pb - d.point)) : d.axis;
    }
    const Eigen::Vector3d pa = pose(a).pos;
    for (int i : scene_->dofsOf(a)) {
      const DofAxis& d = axes_[static_cast<size_t>(i)];
      if (d.isAngular)
        J->col(i) -= d.axis.cross(pa - d.point) + d.axis.cross(x);
      else
        J->col(i) -= d.axis;
    }
    *J = Ra.transpose() * (*J);
  }
  return Ra.transpose() * x;
}

void SceneState::allJacobians(std::vector<Eigen::MatrixXd>& Jpos,
                              std::vector<Eigen::MatrixXd>& Jang) const {
  const size_t n = static_cast<size_t>(scene_->numFrames());
  Jpos.resize(n);
  Jang.resize(n);
  for (size_t f = 0; f < n; ++f) {
    const int fi = static_cast<int>(f);
    Jpos[f].setZero(3, scene_->numQ());
    Jang[f].setZero(3, scene_->numQ());
    const Eigen::Vector3d& p = world_[f].pos;
    for (int i : scene_->dofsOf(fi)) {
      const DofAxis& a = axes_[static_cast<size_t>(i)];
      if (a.isAngular) {
        Jpos[f].col(i) = a.axis.cross(p - a.point);
        Jang[f].col(i) = a.axis;
      } else {
        Jpos[f].col(i) = a.axis;
      }
    }
  }
}

}  // namespace corvid::geometry
