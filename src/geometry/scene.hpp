#pragma once
/// @file
/// The immutable scene model: a tree of frames with joints, shapes, masses and roles, and the
/// layout of the generalised coordinates q that the current set of joints defines.
/// Algorithms that scribble (forward kinematics, Jacobians, distances) work on a SceneState.

#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry/frame.hpp"

namespace corvid::geometry {

/// The q entries of one moving joint.
struct JointBlock {
  int frame = -1;  ///< the frame carrying the joint
  JointType type = JointType::kFixed;
  int start = 0;       ///< first q index
  int dim = 0;         ///< number of q entries
  int generation = 0;  ///< see Joint::generation; (frame, generation) is the joint's identity
};

/// A kinematic scene. Frame indices never change once a frame is added, including across
/// kinematic switches, so frame indices are valid in every configuration derived from the
/// same loaded scene. The q layout is one block per frame with a moving joint, in frame
/// index order (robot joints first, since the loader adds the robot first).
///
/// Copying is cheap (a vector of frames; mesh vertices are shared), which is how a
/// configuration with switches applied is made (see kinematic_switch.hpp).
class Scene {
 public:
  Scene() = default;

  /// Appends a frame; returns its index. Throws std::invalid_argument when the name is
  /// empty or taken, the parent index is invalid (must be -1 or an existing frame), the joint
  /// limits have the wrong size, or the shape is invalid. Its joint's q entries get the
  /// value `q0` (size jointDim; empty = zeros, or identity quaternion for kFree).
  int addFrame(Frame f, const Eigen::VectorXd& q0 = Eigen::VectorXd());

  int numFrames() const { return static_cast<int>(frames_.size()); }
  const Frame& frame(int i) const { return frames_.at(static_cast<size_t>(i)); }
  const std::vector<Frame>& frames() const { return frames_; }
  /// Index of the frame called `name`, or -1.
  int find(const std::string& name) const;
  /// Index of the frame called `name`; throws std::out_of_range naming it when absent.
  int index(const std::string& name) const;
  /// Indices of frames with the role, in index order.
  std::vector<int> framesWithRole(Role r) const;

  /// Number of generalised coordinates.
  int numQ() const { return numQ_; }
  /// One block per moving joint, in q order.
  const std::vector<JointBlock>& jointBlocks() const { return blocks_; }
  /// First q index of the frame's joint, or -1 when the joint is fixed.
  int qStart(int frame) const { return qStart_.at(static_cast<size_t>(frame)); }
  /// Block index of the joint (frame, generation), or -1 when this configuration has no
  /// such joint. Use it to link the same joint's q entries across time slices.
  int findBlock(int frame, int generation) const;
  /// The q entries that move frame f (its own joint and its ancestors'), ascending: the
  /// only columns of f's Jacobians that can be non-zero.
  const std::vector<int>& dofsOf(int f) const { return dofs_.at(static_cast<size_t>(f)); }
  /// Default configuration (initial joint values from the scene file, or the values a switch
  /// computed).
  const Eigen::VectorXd& q0() const { return q0_; }
  void setQ0(const Eigen::VectorXd& q);
  /// Joint limits per q entry (+-infinity when unlimited).
  Eigen::VectorXd qLower() const;
  Eigen::VectorXd qUpper() const;
  /// A readable name per q entry, e.g. "right_s0" or "redBall#1.qw".
  std::vector<std::string> qNames() const;

  /// Frames ordered parents-before-children (what forward kinematics walks).
  const std::vector<int>& topologicalOrder() const { return order_; }
  /// True when `ancestor` is f itself or one of its ancestors.
  bool isAncestor(int ancestor, int f) const;
  /// Root of f's rigid body: the nearest ancestor-or-self whose joint moves or whose parent
  /// is the world. Frames with the same body root move as one rigid body.
  int bodyRoot(int f) const;

  /// Whether the pair (a, b) is subject to collision queries: both have geometry and
  /// `collides`, they are on different rigid bodies, the bodies are not directly attached to
  /// each other (parent body and child body), and the pair of bodies was not excluded.
  bool collisionPairActive(int a, int b) const;
  /// Excludes the pair of rigid bodies of frames a and b from collision queries (e.g. robot
  /// links that overlap by construction).
  void excludeCollision(int a, int b);

  /// Replaces frame i's parent, origin, joint and post (used by kinematic switches). Throws
  /// std::invalid_argument when the new parent is i or one of its descendants. The frame's
  /// q entries get `q0`. Rebuilds the q layout.
  void reattach(int i, int parent, const Pose& origin, const Joint& joint, const Pose& post,
                const Eigen::VectorXd& q0);

  /// Mutable access to non-kinematic attributes (shape, mass, colour, roles, collides) while
  /// building a scene. Changing parent/joint through it is not allowed: use reattach().
  Frame& editFrame(int i) { return frames_.at(static_cast<size_t>(i)); }

 private:
  void rebuild(const std::vector<Eigen::VectorXd>& jointQ0);
  std::vector<Eigen::VectorXd> jointValues() const;

  std::vector<Frame> frames_;
  std::unordered_map<std::string, int> byName_;
  std::vector<JointBlock> blocks_;
  std::vector<int> qStart_;
  std::vector<std::vector<int>> dofs_;
  std::vector<int> order_;
  std::vector<std::pair<int, int>> excluded_;  ///< body-root pairs, a < b
  Eigen::VectorXd q0_;
  int numQ_ = 0;
};

}  // namespace corvid::geometry
