// The URDF features of public humanoid files, on hand-written fixtures: point masses, massless
// finger chains (locked, regularised or refused), mimic joints (locked or independent) and
// non-unit axes, and the ROS-only parts of a description (ros_extras). Their dynamics go
// through the oracles of the other tests too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "control/rbd/dynamics.h"
#include "rbd_test_util.h"

namespace moth::control::rbd::testing {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kExact = 1e-15;  // a few roundings of unit-size numbers

const LockedJoint& locked(const Model& model, const std::string& name) {
  for (const LockedJoint& lock : model.locked_joints) {
    if (lock.name == name) return lock;
  }
  throw std::runtime_error("no locked joint " + name);
}

const Frame& frame(const Model& model, const std::string& name) {
  return model.frames[static_cast<std::size_t>(require_frame(model, name))];
}

TEST(RbdUrdfFeatures, HandLocksMimicJointsAndTheMasslessThumbByDefault) {
  const Model model = load_urdf_file(test_urdf("hand"));
  EXPECT_THAT(model.joint_name, ElementsAre("wrist_pitch", "finger_1", "grip_left"));
  ASSERT_EQ(model.locked_joints.size(), 4u);
  // In tree order, a chain's parent joint first.
  EXPECT_EQ(model.locked_joints[0].name, "finger_2");
  EXPECT_EQ(model.locked_joints[2].name, "thumb_1");
  EXPECT_EQ(model.locked_joints[3].name, "thumb_2");
  const LockedJoint& finger_2 = locked(model, "finger_2");
  EXPECT_EQ(finger_2.reason, LockReason::kMimic);
  EXPECT_EQ(finger_2.master, "finger_1");
  EXPECT_DOUBLE_EQ(finger_2.multiplier, 0.8);
  EXPECT_DOUBLE_EQ(finger_2.offset, 0.1);
  EXPECT_DOUBLE_EQ(finger_2.position, 0.1);  // offset + 0.8 x the master's reference 0
  const LockedJoint& grip_right = locked(model, "grip_right");
  EXPECT_EQ(grip_right.reason, LockReason::kMimic);
  EXPECT_EQ(grip_right.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(grip_right.position, 0.0);
  EXPECT_EQ(locked(model, "thumb_1").reason, LockReason::kMassless);
  EXPECT_EQ(locked(model, "thumb_2").reason, LockReason::kMassless);
  EXPECT_TRUE(model.warnings.empty());

  // A locked joint is a fixed joint at its position: finger_dist hangs 0.04 m below
  // finger_prox, turned 0.1 rad about the normalised (1, 1, 0).
  const Frame& dist = frame(model, "finger_dist");
  EXPECT_EQ(dist.body, 2);
  EXPECT_LT((dist.placement.p - Vector3(0, 0, -0.04)).norm(), kExact);
  EXPECT_LT((dist.placement.R - axis_rotation(Vector3(1, 1, 0).normalized(), 0.1)).norm(), kExact);
  for (const char* name : {"thumb_prox", "thumb_dist", "thumb_tip", "jaw_right", "palm_sensor"}) {
    EXPECT_EQ(frame(model, name).body, 1) << name;  // all on the palm body
  }
  // Masses: the palm body carries the palm, the point-mass sensor and the locked right jaw.
  EXPECT_NEAR(model.inertia[1].mass, 0.4 + 0.05 + 0.05, 1e-15);
  EXPECT_NEAR(model.inertia[2].mass, 0.03 + 0.02, 1e-15);
  EXPECT_NEAR(model.mass_kg, 1.8, 1e-14);
  EXPECT_EQ(model.regularization_mass_kg, 0.0);
}

TEST(RbdUrdfFeatures, NonUnitAxesAreNormalised) {
  const Model model = load_urdf_file(test_urdf("hand"));
  EXPECT_LT((model.joint_axis[1] - Vector3::UnitY()).norm(), kExact);                   // "0 2 0"
  EXPECT_LT((model.joint_axis[2] - Vector3(1, 1, 0) / std::sqrt(2.0)).norm(), kExact);  // "1 1 0"
  EXPECT_LT((model.joint_axis[3] - Vector3::UnitZ()).norm(), kExact);                   // "0 0 2"
  EXPECT_LT((model.motion_subspace[3] - (Vector6() << 0, 0, 1, 0, 0, 0).finished()).norm(),
            kExact);  // prismatic: the slide is 1 m per unit of q, not 2
}

TEST(RbdUrdfFeatures, RegularizeKeepsTheMasslessThumbWithASmallInertia) {
  UrdfOptions options;
  options.massless_joints = MasslessJoints::kRegularize;
  const Model model = load_urdf_file(test_urdf("hand"), options);
  EXPECT_THAT(model.joint_name,
              ElementsAre("wrist_pitch", "finger_1", "grip_left", "thumb_1", "thumb_2"));
  EXPECT_THAT(model.regularized_bodies, ElementsAre(4, 5));
  ASSERT_EQ(model.warnings.size(), 2u);
  EXPECT_THAT(model.warnings[0], AllOf(HasSubstr("thumb_1"), HasSubstr("regularize")));
  EXPECT_NEAR(model.regularization_mass_kg, 2e-3, 1e-18);
  EXPECT_NEAR(model.mass_kg, 1.802, 1e-14);
  for (const int b : {4, 5}) {
    const Inertia& I = model.inertia[static_cast<std::size_t>(b)];
    EXPECT_DOUBLE_EQ(I.mass, 1e-3);
    EXPECT_EQ(I.h, Vector3::Zero());                                // at the joint origin
    EXPECT_LT((I.I_O - 1e-7 * Matrix3::Identity()).norm(), 1e-22);  // 1 g x (1 cm)^2
  }
  // M is positive definite; its smallest eigenvalue is of the regularisation's order.
  Data data(model);
  Eigen::VectorXd q(model.nq);
  neutral_configuration(model, q);
  crba(model, data, q);
  const double smallest =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(data.M).eigenvalues().minCoeff();
  EXPECT_GT(smallest, 0.0);
  EXPECT_LT(smallest, 1e-6);
}

TEST(RbdUrdfFeatures, MasslessErrorSaysTheInertialHasMassZero) {
  UrdfOptions options;
  options.massless_joints = MasslessJoints::kError;
  try {
    (void)load_urdf_file(test_urdf("hand"), options);
    ADD_FAILURE() << "the massless thumb loaded";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("hand.urdf:120: link 'thumb_prox'"),
                                HasSubstr("moved by joint 'thumb_1'"),
                                HasSubstr("its <inertial> has mass 0")));
  }
}

TEST(RbdUrdfFeatures, IndependentMimicJointsAreDofsWithAWarning) {
  UrdfOptions options;
  options.mimic_joints = MimicJoints::kIndependent;
  const Model model = load_urdf_file(test_urdf("hand"), options);
  EXPECT_THAT(model.joint_name,
              ElementsAre("wrist_pitch", "finger_1", "finger_2", "grip_left", "grip_right"));
  ASSERT_EQ(model.warnings.size(), 2u);
  EXPECT_THAT(model.warnings[0], AllOf(HasSubstr("finger_2"), HasSubstr("mimics 'finger_1'")));
  EXPECT_EQ(model.locked_joints.size(), 2u);  // the thumb
}

// A massless link between two joints is not a leaf chain: it stays, and M is regular because
// what the joints move has mass. A body of point masses is a valid body.
TEST(RbdUrdfFeatures, MasslessIntermediateLinkAndPointMassBody) {
  const Model model = load_urdf_file(test_urdf("point_masses"));
  EXPECT_THAT(model.joint_name, ElementsAre("yaw", "pitch"));
  EXPECT_TRUE(model.locked_joints.empty());
  EXPECT_EQ(model.inertia[1].mass, 0.0);  // gimbal
  EXPECT_NEAR(model.inertia[2].mass, 0.8, 1e-15);
  // The bob's rotational inertia about its centre of mass is that of two points: zero about
  // the line through them.
  const Vector3 moments =
      Eigen::SelfAdjointEigenSolver<Matrix3>(model.inertia[2].inertia_about_com()).eigenvalues();
  EXPECT_LT(std::abs(moments(0)), 1e-15);
  EXPECT_GT(moments(1), 0.0);
  EXPECT_NEAR(model.mass_kg, 2.0 + 0.1 + 0.8, 1e-15);
}

// What a ROS description carries besides dynamics (meshes, <gazebo>, <transmission>, top-level
// <sensor>, a massless root link, dont_collapse, "E" exponents) is ignored; a chain of mimic
// joints is locked joint by joint, each at its offset.
TEST(RbdUrdfFeatures, RosExtrasAreIgnoredAndAMimicChainIsLocked) {
  const Model model = load_urdf_file(test_urdf("ros_extras"));
  EXPECT_THAT(model.joint_name, ElementsAre("grip", "hip"));  // siblings by name
  EXPECT_TRUE(model.warnings.empty());
  EXPECT_EQ(model.frames.size(), 7u);
  ASSERT_EQ(model.locked_joints.size(), 2u);
  EXPECT_EQ(model.locked_joints[0].name, "finger_prox_joint");
  EXPECT_DOUBLE_EQ(model.locked_joints[0].multiplier, 2.0);
  EXPECT_DOUBLE_EQ(model.locked_joints[0].position, 0.0);
  const LockedJoint& dist = locked(model, "finger_dist_joint");
  EXPECT_EQ(dist.reason, LockReason::kMimic);
  EXPECT_EQ(dist.master, "grip");
  EXPECT_DOUBLE_EQ(dist.multiplier, -2.0);
  EXPECT_DOUBLE_EQ(dist.position, 0.1);
  EXPECT_NEAR(model.mass_kg, 5.0 + 2.0 + 0.3 + 0.05 + 0.03, 1e-14);
  // The massless root and the pelvis are one body: the pelvis' 5 kg at z = 0.05 m,
  // I_O = I_C + m (c.c 1 - c c^T) = diag(0.05 + 0.0125, 0.04 + 0.0125, 0.03).
  EXPECT_EQ(frame(model, "pelvis").body, 0);
  EXPECT_DOUBLE_EQ(model.inertia[0].mass, 5.0);
  EXPECT_LT(
      (model.inertia[0].I_O - Vector3(0.0625, 0.0525, 0.03).asDiagonal().toDenseMatrix()).norm(),
      kExact);
  // "2.5E-02" and "4E-03" about the thigh's COM at z = -0.15 m: ixx 0.025 + 2 x 0.0225.
  const int thigh = frame(model, "thigh").body;
  EXPECT_LT((model.inertia[static_cast<std::size_t>(thigh)].I_O -
             Vector3(0.07, 0.07, 0.004).asDiagonal().toDenseMatrix())
                .norm(),
            kExact);
  EXPECT_EQ(frame(model, "thigh_marker").body, thigh);
  // The locked chain: finger_dist 0.09 m below the grip body's origin, turned by its offset.
  const Frame& tip = frame(model, "finger_dist");
  EXPECT_EQ(tip.body, frame(model, "grip_base").body);
  EXPECT_LT((tip.placement.p - Vector3(0, 0, -0.09)).norm(), kExact);
  EXPECT_LT((tip.placement.R - axis_rotation(Vector3::UnitX(), 0.1)).norm(), kExact);
}

TEST(RbdUrdfFeatures, OptionNamesParse) {
  EXPECT_EQ(parse_massless_joints("lock"), MasslessJoints::kLock);
  EXPECT_EQ(parse_massless_joints("regularize"), MasslessJoints::kRegularize);
  EXPECT_EQ(parse_massless_joints("error"), MasslessJoints::kError);
  EXPECT_EQ(parse_mimic_joints("independent"), MimicJoints::kIndependent);
  EXPECT_STREQ(massless_joints_name(MasslessJoints::kRegularize), "regularize");
  EXPECT_STREQ(mimic_joints_name(MimicJoints::kLock), "lock");
  try {
    (void)parse_massless_joints("drop");
    ADD_FAILURE() << "'drop' parsed";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("lock, regularize or error"), HasSubstr("'drop'")));
  }
  EXPECT_THROW((void)parse_mimic_joints("couple"), std::invalid_argument);
}

}  // namespace
}  // namespace moth::control::rbd::testing
