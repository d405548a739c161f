// Scene files: the format's features, and every error naming the file and the line.

#include <gtest/gtest.h>

#include <fstream>

#include "common/diagnostics.hpp"
#include "geometry/scene_state.hpp"
#include "io/scene_loader.hpp"

namespace corvid::io {
namespace {

const std::string kDir = std::string(CORVID_SOURCE_DIR) + "/tests/io/";

/// Loads `text` as if it were tests/io/inline.yaml; expects an InputError at `line` whose
/// message contains `what`.
void expectError(const std::string& text, int line, const std::string& what,
                 ExitCode code = ExitCode::kInputError) {
  try {
    loadSceneFromString(text, kDir + "inline.yaml");
    FAIL() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, kDir + "inline.yaml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    EXPECT_EQ(e.code(), code);
  }
}

TEST(SceneLoader, ReadsShapesPosesRolesAndParents) {
  const std::string text = R"(frames:
  - name: table
    shape: ssBox
    size: [2.0, 3.0, 0.04, 0.02]
    pos: [0.8, 0, 0.7]
    roles: [table]
  - name: ball
    shape: sphere
    size: [0.05]
    pos: [0.1, 0.2, 0.3]
    mass: 0.1
    colour: [1, 0, 0]
    roles: [object]
  - name: tip
    parent: table
    poseIn: world
    shape: capsule
    size: [0.2, 0.01]
    pos: [1.0, 0.0, 0.8]
    rpy: [0, 0, 1.5707963267948966]
  - name: can
    shape: cylinder
    size: [0.2, 0.05]
    radius: 0.01
    quat: [0, 0, 0, 1]
  - name: hull
    shape: mesh
    vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]
    radius: 0.005
    collides: false
)";
  geometry::Scene sc = loadSceneFromString(text, kDir + "inline.yaml");
  ASSERT_EQ(sc.numFrames(), 5);
  EXPECT_EQ(sc.numQ(), 0);
  const auto& table = sc.frame(sc.index("table"));
  EXPECT_EQ(table.shape.type, geometry::ShapeType::kSsBox);
  EXPECT_EQ(table.shape.radius, 0.02);
  EXPECT_TRUE(table.hasRole(geometry::kRoleSupport));
  const auto& ball = sc.frame(sc.index("ball"));
  EXPECT_EQ(ball.shape.radius, 0.05);
  EXPECT_EQ(ball.mass, 0.1);
  EXPECT_EQ(ball.colour, Eigen::Vector4d(1, 0, 0, 1));
  geometry::SceneState st(sc);
  const int tip = sc.index("tip");
  EXPECT_EQ(sc.frame(tip).parent, sc.index("table"));
  EXPECT_LT((st.pose(tip).pos - Eigen::Vector3d(1.0, 0, 0.8)).norm(), 1e-12);
  EXPECT_LT((sc.frame(tip).origin.pos - Eigen::Vector3d(0.2, 0, 0.1)).norm(), 1e-12);
  EXPECT_LT((st.rotation(tip) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_EQ(sc.frame(sc.index("can")).shape.size, Eigen::Vector3d(0.1, 0.1, 0.2));
  EXPECT_FALSE(sc.frame(sc.index("hull")).collides);
  EXPECT_EQ(sc.frame(sc.index("hull")).shape.vertices->size(), 4u);
}

TEST(SceneLoader, ErrorsNameTheFileAndLine) {
  expectError("frames:\n  - name: a\n    parent: nowhere\n", 3, "unknown parent frame 'nowhere'");
  expectError("frames:\n  - name: a\n    shape: ssBox\n    pos: [0, 0, 0]\n", 2, "needs 'size'");
  expectError("frames:\n  - name: a\n    shape: sphere\n    size: [0.1]\n    mass: -1\n", 5,
              "mass must be positive");
  expectError("frames:\n  - name: a\n    shape: sphere\n    size: [0.1]\n    mass: 0\n", 5,
              "mass must be positive");
  expectError("frames:\n  - name: a\n    shape: sphere\n    size: [0.1]\n    roles: [object]\n", 2,
              "needs a 'mass'");
  expectError("frames:\n  - name: a\n    shape: ssBox\n    size: [0.1, 0.1]\n", 4,
              "ssBox size needs 3 to 4 numbers");
  expectError("frames:\n  - name: a\n    shape: ssBox\n    size: [0.1, 0.1, 0.1, 0.2]\n", 4,
              "exceeds half");
  expectError("frames:\n  - name: a\n    shape: blob\n", 3, "unknown shape 'blob'");
  expectError("frames:\n  - name: a\n    colour: [1, 0, 0]\n    sise: [1]\n", 4,
              "unknown key 'sise'");
  expectError("frames:\n  - name: a\n  - name: a\n", 3, "exists already");
  expectError("frames:\n  - name: a\n    pos: [0, 0, x]\n", 3, "must be a number");
  expectError("frames: [\n  - name\n", 2, "");
  expectError("robot:\n  pos: [0, 0, 0]\n", 2, "robot needs 'urdf'");
  expectError("robot:\n  urdf: missing.urdf\n", 2, "cannot open URDF file");
  expectError("robot:\n  urdf: broken.urdf\n", 2, "does not parse");
  expectError("robot:\n  urdf: ../../problems/robots/arm7.urdf\n  q0: {arm_e1: 3.0}\n", 3,
              "outside its limits [-0.050000, 2.618000]");
  expectError("robot:\n  urdf: ../../problems/robots/arm7.urdf\n  q0: {elbow: 0.1}\n", 3,
              "no moving joint 'elbow'");
  expectError("robot:\n  urdf: ../../problems/robots/arm7.urdf\n  grippers: [hand]\n", 3,
              "no frame 'hand'");
  expectError("excludeCollisions:\n  - [a, b]\n", 2, "unknown frame 'a'");
  expectError("frames:\n  - name: a\n    collides: maybe\n", 3, "bad conversion");
}

TEST(SceneLoader, MissingFileIsAnInputError) {
  EXPECT_THROW(loadScene(kDir + "does-not-exist.yaml"), InputError);
}

}  // namespace
}  // namespace corvid::io
