#include "geometry/kinematic_switch.hpp"

#include <cmath>
#include <stdexcept>

#include "geometry/scene_state.hpp"

namespace corvid::geometry {

namespace {

double yawOf(const Eigen::Quaterniond& r) {
  Eigen::Matrix3d R = r.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

/// Twist angle of rotation r about the unit axis (swing-twist decomposition).
double twistAngle(const Eigen::Quaterniond& r, const Eigen::Vector3d& axis) {
  return 2.0 * std::atan2(r.vec().dot(axis), r.w());
}

Eigen::VectorXd fitJoint(const Joint& j, const Pose& T) {
  Eigen::VectorXd q(j.dim());
  switch (j.type) {
    case JointType::kFixed:
      break;
    case JointType::kRevolute:
      q(0) = twistAngle(T.rot, j.axis);
      break;
    case JointType::kPrismatic:
      q(0) = T.pos.dot(j.axis);
      break;
    case JointType::kTransX:
      q(0) = T.pos.x();
      break;
    case JointType::kPlanar:
      q << T.pos.x(), T.pos.y(), yawOf(T.rot);
      break;
    case JointType::kFree: {
      Eigen::Quaterniond r = T.rot.normalized();
      q << T.pos, r.w(), r.x(), r.y(), r.z();
      break;
    }
  }
  return q;
}

}  // namespace

Configuration applySwitch(const Scene& scene, const Eigen::VectorXd& q, const KinematicSwitch& sw) {
  const int f = scene.find(sw.frame);
  if (f < 0) throw std::invalid_argument("switch: no frame named '" + sw.frame + "'");
  int p = -1;
  if (!sw.parent.empty() && sw.parent != "world") {
    p = scene.find(sw.parent);
    if (p < 0) throw std::invalid_argument("switch: no parent frame named '" + sw.parent + "'");
    if (scene.isAncestor(f, p))
      throw std::invalid_argument("switch: cannot attach '" + sw.frame + "' to '" + sw.parent +
                                  "', which is the frame itself or below it");
  }
  SceneState st(scene);
  st.setQ(q);
  const Pose Xp = p >= 0 ? st.pose(p) : Pose();
  const Pose Xrel = Xp.inverse() * st.pose(f);

  Joint j;
  j.type = sw.type;
  j.axis = sw.axis.normalized();
  j.generation = scene.frame(f).joint.generation + 1;
  j.name = sw.frame + "#" + std::to_string(j.generation);
  j.setUnlimited();
  if (sw.lower) j.lower = *sw.lower;
  if (sw.upper) j.upper = *sw.upper;

  Pose origin, post;
  Eigen::VectorXd qj;
  if (sw.origin) {
    origin = *sw.origin;
    post = sw.post ? *sw.post : Pose();
    qj = fitJoint(j, origin.inverse() * Xrel * post.inverse());
  } else {
    switch (sw.type) {
      case JointType::kFree:
        qj = fitJoint(j, Xrel);
        break;
      case JointType::kPlanar: {
        const double yaw = yawOf(Xrel.rot);
        origin = Pose::translation(0, 0, Xrel.pos.z());
        post.rot = Eigen::Quaterniond(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ())) * Xrel.rot;
        post.rot.normalize();
        qj = Eigen::Vector3d(Xrel.pos.x(), Xrel.pos.y(), yaw);
        break;
      }
      default:
        origin = Xrel;
        qj = Eigen::VectorXd::Zero(j.dim());
        break;
    }
  }
  Configuration out{scene, q};
  out.scene.setQ0(q);
  out.scene.reattach(f, p, origin, j, post, qj);
  out.q = out.scene.q0();
  return out;
}

Configuration applySwitches(const Scene& scene, const Eigen::VectorXd& q,
                            const std::vector<KinematicSwitch>& switches) {
  Configuration c{scene, q};
  for (const auto& sw : switches) c = applySwitch(c.scene, c.q, sw);
  return c;
}

Eigen::VectorXd transferQ(const Scene& from, const Eigen::VectorXd& qFrom, const Scene& to,
                          const Eigen::VectorXd& fill) {
  if (qFrom.size() != from.numQ() || fill.size() != to.numQ())
    throw std::invalid_argument("transferQ: q sizes " + std::to_string(qFrom.size()) + "/" +
                                std::to_string(fill.size()) + " do not match the layouts " +
                                std::to_string(from.numQ()) + "/" + std::to_string(to.numQ()));
  Eigen::VectorXd q = fill;
  for (const auto& b : to.jointBlocks()) {
    int k = from.findBlock(b.frame, b.generation);
    if (k < 0) continue;
    q.segment(b.start, b.dim) =
        qFrom.segment(from.jointBlocks()[static_cast<size_t>(k)].start, b.dim);
  }
  return q;
}

}  // namespace corvid::geometry
