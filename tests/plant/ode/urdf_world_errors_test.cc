// Bad URDFs fail at load time with a message naming the file and the element.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "plant/ode/urdf_world.h"
#include "tests/plant/ode/test_support.h"

namespace moth::plant::ode {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::test_urdf;

std::string load_error(const std::string& path) {
  try {
    const UrdfWorld world(path, UrdfWorldOptions{});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfWorldErrors, MissingFileNamesThePath) {
  const std::string path = test_urdf("no_such_robot.urdf");
  EXPECT_THAT(load_error(path), AllOf(HasSubstr(path), HasSubstr("cannot open")));
}

TEST(UrdfWorldErrors, FloatingJointIsRejectedByName) {
  EXPECT_THAT(load_error(test_urdf("bad_floating.urdf")),
              AllOf(HasSubstr("bad_floating.urdf"), HasSubstr("joint 'free_joint'"),
                    HasSubstr("'floating'")));
}

TEST(UrdfWorldErrors, PlanarJointIsRejectedByName) {
  EXPECT_THAT(load_error(test_urdf("bad_planar.urdf")),
              AllOf(HasSubstr("joint 'plane_joint'"), HasSubstr("'planar'")));
}

TEST(UrdfWorldErrors, UnknownJointTypeQuotesUrdfdom) {
  // urdfdom refuses the file; its own message (joint and type) is carried in the exception.
  EXPECT_THAT(load_error(test_urdf("bad_unknown_type.urdf")),
              AllOf(HasSubstr("bad_unknown_type.urdf"), HasSubstr("urdfdom"),
                    HasSubstr("ball_joint"), HasSubstr("ball")));
}

TEST(UrdfWorldErrors, MovingLinkWithoutInertialIsRejected) {
  EXPECT_THAT(
      load_error(test_urdf("bad_missing_inertial.urdf")),
      AllOf(HasSubstr("link 'link1'"), HasSubstr("joint 'elbow'"), HasSubstr("no <inertial>")));
}

TEST(UrdfWorldErrors, InertiaThatIsNotPositiveDefiniteIsRejected) {
  EXPECT_THAT(load_error(test_urdf("bad_not_positive_definite.urdf")),
              AllOf(HasSubstr("link 'link1' <inertial> <inertia>"),
                    HasSubstr("not positive definite"), HasSubstr("-0.01")));
}

TEST(UrdfWorldErrors, InertiaBreakingTheTriangleInequalityIsRejected) {
  EXPECT_THAT(load_error(test_urdf("bad_triangle.urdf")),
              AllOf(HasSubstr("link 'link1' <inertial> <inertia>"),
                    HasSubstr("triangle inequality"), HasSubstr("0.05")));
}

TEST(UrdfWorldErrors, NonPositiveMassIsRejected) {
  EXPECT_THAT(load_error(test_urdf("bad_mass.urdf")),
              AllOf(HasSubstr("link 'link1' <inertial> <mass>"), HasSubstr("-2")));
}

TEST(UrdfWorldErrors, MeshCollisionIsRejected) {
  EXPECT_THAT(load_error(test_urdf("bad_mesh.urdf")),
              AllOf(HasSubstr("link 'link1' <collision name='shell'>"), HasSubstr("box")));
}

}  // namespace
}  // namespace moth::plant::ode
