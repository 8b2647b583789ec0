// Bad URDFs fail at load time with a message naming the file and the element.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "plant/ode/urdf_world.h"
#include "tests/plant/ode/test_support.h"

namespace moth::plant::ode {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::test_urdf;

std::string load_error(const std::string& path, const UrdfWorldOptions& options = {}) {
  try {
    const UrdfWorld world(path, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

// The URDF checks are control/rbd's reader's (its tests cover each class of bad file); the
// world passes its messages on unchanged, with the file, the line and the element.
std::string rbd_urdf(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/tests/control/rbd/urdf/" + name;
}

TEST(UrdfWorldErrors, MissingFileNamesThePath) {
  const std::string path = test_urdf("no_such_robot.urdf");
  EXPECT_THAT(load_error(path), AllOf(HasSubstr(path), HasSubstr("cannot open")));
}

TEST(UrdfWorldErrors, TheReadersErrorsPassThrough) {
  EXPECT_THAT(load_error(rbd_urdf("bad_floating.urdf")),
              AllOf(HasSubstr("bad_floating.urdf:5:"), HasSubstr("joint 'free_joint'"),
                    HasSubstr("'floating'")));
  EXPECT_THAT(load_error(rbd_urdf("bad_inertia.urdf")),
              AllOf(HasSubstr("bad_inertia.urdf:7: link 'lever' <inertial> <inertia>"),
                    HasSubstr("not positive semi-definite"), HasSubstr("-0.01")));
  UrdfWorldOptions options;
  options.urdf.massless_joints = control::rbd::MasslessJoints::kError;
  EXPECT_THAT(
      load_error(rbd_urdf("bad_missing_inertial.urdf"), options),
      AllOf(HasSubstr("link 'forearm'"), HasSubstr("joint 'elbow'"), HasSubstr("no <inertial>")));
}

TEST(UrdfWorldErrors, MasslessLeafChainsAreLockedLikeRbdsModel) {
  const UrdfWorld world(rbd_urdf("hand.urdf"), UrdfWorldOptions{});
  EXPECT_EQ(world.joint_count(), 3u);
  EXPECT_EQ(world.model().locked_joints.size(), 4u);
  EXPECT_EQ(world.body_count(), 4u);
  // The locked thumb is a frame on the palm's ODE body.
  EXPECT_EQ(world.body(static_cast<std::size_t>(world.link_index("thumb_tip"))),
            world.body(static_cast<std::size_t>(world.link_index("palm"))));
}

// rbd accepts a massless link between two joints and a body made of point masses (M stays
// regular); ODE needs mass and a positive definite inertia on every body.
TEST(UrdfWorldErrors, BodiesOdeCannotIntegrateAreRefused) {
  EXPECT_THAT(load_error(rbd_urdf("point_masses.urdf")),
              AllOf(HasSubstr("point_masses.urdf: link 'gimbal' (moved by joint 'yaw')"),
                    HasSubstr("no mass")));
}

TEST(UrdfWorldErrors, APointMassBodyIsRefusedByName) {
  // A lone point mass 0.3 m off a hinge: a regular M for rbd, a singular inertia for ODE.
  const std::string path = ::testing::TempDir() + "/moth_point_mass_pendulum.urdf";
  std::ofstream(path) << "<robot name='p'><link name='base'><inertial><mass value='1'/><inertia "
                         "ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.01'/></inertial>"
                         "</link><joint name='hinge' type='continuous'><parent link='base'/>"
                         "<child link='bob'/><axis xyz='0 1 0'/></joint><link name='bob'>"
                         "<inertial><origin xyz='0 0 -0.3'/><mass value='0.5'/><inertia ixx='0' "
                         "ixy='0' ixz='0' iyy='0' iyz='0' izz='0'/></inertial></link></robot>";
  EXPECT_THAT(load_error(path), AllOf(HasSubstr("link 'bob' (moved by joint 'hinge')"),
                                      HasSubstr("singular"), HasSubstr("point mass")));
}

TEST(UrdfWorldErrors, MeshCollisionIsRejected) {
  EXPECT_THAT(load_error(test_urdf("bad_mesh.urdf")),
              AllOf(HasSubstr("link 'link1' <collision name='shell'>"), HasSubstr("box")));
}

}  // namespace
}  // namespace moth::plant::ode
