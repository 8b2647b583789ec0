// Structure and figures of the humanoid models as the ODE world builds them.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "plant/ode/urdf_world.h"
#include "tests/plant/ode/test_support.h"

namespace moth::plant::ode {
namespace {

using testing::robot_urdf;

// Depth-first, siblings alphabetical by joint name (urdfdom's order): waist -> chest_yaw
// before l_hip_yaw before r_hip_yaw; chest -> l_shoulder_pitch, neck_yaw, r_shoulder_pitch.
std::vector<std::string> expected_joints(bool wrist_roll) {
  std::vector<std::string> names = {"chest_yaw", "chest_pitch"};
  auto arm = [&](const std::string& s) {
    for (const char* j : {"_shoulder_pitch", "_shoulder_roll", "_shoulder_yaw", "_elbow",
                          "_wrist_yaw", "_wrist_pitch"}) {
      names.push_back(s + j);
    }
    if (wrist_roll) names.push_back(s + "_wrist_roll");
    names.push_back(s + "_gripper");
  };
  arm("l");
  names.push_back("neck_yaw");
  names.push_back("neck_pitch");
  arm("r");
  for (const char* s : {"l", "r"}) {
    for (const char* j :
         {"_hip_yaw", "_hip_roll", "_hip_pitch", "_knee", "_ankle_pitch", "_ankle_roll"}) {
      names.push_back(std::string(s) + j);
    }
  }
  return names;
}

void expect_joint_order(const UrdfWorld& world, const std::vector<std::string>& names) {
  ASSERT_EQ(world.joint_count(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(world.joint_name(i), names[i]) << "joint " << i;
    EXPECT_EQ(world.joint_index(names[i]), static_cast<int>(i));
  }
  EXPECT_EQ(world.joint_index("no_such_joint"), -1);
  EXPECT_EQ(world.link_index("no_such_link"), -1);
  EXPECT_EQ(world.link_name(0), "waist");  // the root is the base
  // One ODE body per movable joint plus the root; named frames ride on their parent's body.
  EXPECT_EQ(world.body_count(), names.size() + 1);
}

double height_at_zero_pose(UrdfWorld& world, double* sole_geom_bottom_z) {
  const Eigen::VectorXd zeros =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(world.joint_count()));
  world.set_state(Eigen::Vector3d(0.3, -0.2, 0.81), Eigen::Quaterniond::Identity(),
                  Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), zeros, zeros);
  Eigen::Vector3d p_top, p_sole, v, w;
  Eigen::Quaterniond quat;
  world.link_state(static_cast<std::size_t>(world.link_index("head_top")), p_top, quat, v, w);
  world.link_state(static_cast<std::size_t>(world.link_index("l_sole")), p_sole, quat, v, w);
  double bottom = 1e9;
  for (int i = 0; i < dSpaceGetNumGeoms(world.space()); ++i) {
    dReal aabb[6];
    dGeomGetAABB(dSpaceGetGeom(world.space(), i), aabb);
    bottom = std::min(bottom, aabb[4]);
  }
  *sole_geom_bottom_z = bottom - p_sole.z();
  return p_top.z() - p_sole.z();
}

void expect_named_frames(const UrdfWorld& world, const std::string& palm) {
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    for (const std::string& frame : {s + "_hand", s + "_sole"}) {
      ASSERT_GE(world.link_index(frame), 0) << frame;
    }
    EXPECT_EQ(world.body(static_cast<std::size_t>(world.link_index(s + "_sole"))),
              world.body(static_cast<std::size_t>(world.link_index(s + "_foot"))));
    EXPECT_EQ(world.body(static_cast<std::size_t>(world.link_index(s + "_hand"))),
              world.body(static_cast<std::size_t>(world.link_index(s + palm))));
  }
}

void expect_plausible_limits(const UrdfWorld& world) {
  const control::rbd::Model& model = world.model();
  for (std::size_t j = 0; j < world.joint_count(); ++j) {
    const control::rbd::JointLimits& limits = model.limits[j];
    const std::string& name = world.joint_name(j);
    EXPECT_LE(limits.lower, 0.0) << name;  // the zero pose is inside every range
    EXPECT_GE(limits.upper, 0.0) << name;
    EXPECT_LT(limits.lower, limits.upper) << name;
    EXPECT_GT(limits.velocity, 0.0) << name;
    EXPECT_GT(limits.effort, 0.0) << name;
    EXPECT_EQ(model.joint_type[j + 1], control::rbd::JointType::kRevolute) << name;
  }
}

double ode_mass_sum(const UrdfWorld& world) {
  double sum = 0.0;
  std::set<dBodyID> seen;
  for (std::size_t i = 0; i < world.link_count(); ++i) {
    if (!seen.insert(world.body(i)).second) continue;
    dMass mass;
    dBodyGetMass(world.body(i), &mass);
    sum += mass.mass;
  }
  return sum;
}

TEST(UrdfWorldHrp2, HasThirtyJointsInDepthFirstUrdfOrder) {
  const UrdfWorld world(robot_urdf("hrp2.urdf"), UrdfWorldOptions{});
  expect_joint_order(world, expected_joints(false));
  expect_named_frames(world, "_wrist_pitch_link");
  expect_plausible_limits(world);
}

TEST(UrdfWorldHrp2a, HasThirtyTwoJointsWithAWristRollPerArm) {
  const UrdfWorld world(robot_urdf("hrp2a.urdf"), UrdfWorldOptions{});
  expect_joint_order(world, expected_joints(true));
  expect_named_frames(world, "_wrist_roll_link");
  expect_plausible_limits(world);
}

TEST(UrdfWorldHrp2, WeighsFiftyEightKilograms) {
  // The model is authored to 58.0 kg (Kaneko et al. 2004); merging fixed links and building
  // ODE bodies only adds doubles, so the sum holds to rounding (1e-9 kg).
  for (const char* file : {"hrp2.urdf", "hrp2a.urdf"}) {
    const UrdfWorld world(robot_urdf(file), UrdfWorldOptions{});
    EXPECT_NEAR(world.total_mass_kg(), 58.0, 1e-9) << file;
    EXPECT_NEAR(ode_mass_sum(world), 58.0, 1e-9) << file;
  }
}

TEST(UrdfWorldHrp2, StandsOnePointFiveFourMetresTallWithTheSoleBoxOnTheSolePlane) {
  // 1539 mm sole to head top (Kaneko et al. 2004) at the zero pose; the sole collision box's
  // bottom face lies on the sole frame. Pure kinematics: exact to rounding.
  for (const char* file : {"hrp2.urdf", "hrp2a.urdf"}) {
    UrdfWorld world(robot_urdf(file), UrdfWorldOptions{});
    double sole_gap = 0.0;
    EXPECT_NEAR(height_at_zero_pose(world, &sole_gap), 1.539, 1e-12) << file;
    EXPECT_NEAR(sole_gap, 0.0, 1e-12) << file;
    ASSERT_EQ(dSpaceGetNumGeoms(world.space()), 2) << file;  // two sole boxes
    dVector3 size;
    dGeomBoxGetLengths(dSpaceGetGeom(world.space(), 0), size);
    EXPECT_DOUBLE_EQ(size[0], 0.24);
    EXPECT_DOUBLE_EQ(size[1], 0.14);
  }
}

TEST(UrdfWorldHrp2, FeetAreLevelAndSymmetricAtZeroPose) {
  UrdfWorld world(robot_urdf("hrp2.urdf"), UrdfWorldOptions{});
  Eigen::Vector3d p_l, p_r, v, w;
  Eigen::Quaterniond quat;
  world.link_state(static_cast<std::size_t>(world.link_index("l_sole")), p_l, quat, v, w);
  world.link_state(static_cast<std::size_t>(world.link_index("r_sole")), p_r, quat, v, w);
  EXPECT_NEAR(p_l.z(), -0.81, 1e-12);  // waist 0.81 m above the soles
  EXPECT_NEAR(p_r.z(), p_l.z(), 1e-12);
  EXPECT_NEAR(p_l.y(), -p_r.y(), 1e-12);
  EXPECT_GT(p_l.y(), 0.0);  // y is to the robot's left
}

}  // namespace
}  // namespace moth::plant::ode
