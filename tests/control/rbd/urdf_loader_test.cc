// The URDF loader: structure first (sizes, order, frames, limits, merged inertias), then the
// error for each class of bad file, by pattern.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "rbd_test_util.h"

namespace moth::control::rbd::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(RbdUrdfLoader, PendulumStructure) {
  const Model model = load_urdf_file(test_urdf("pendulum"));
  EXPECT_EQ(model.name, "pendulum");
  EXPECT_EQ(model.njoints, 1);
  EXPECT_EQ(model.nbodies, 2);
  EXPECT_EQ(model.nq, 8);
  EXPECT_EQ(model.nv, 7);
  ASSERT_EQ(model.frames.size(), 2u);
  EXPECT_EQ(model.frames[0].name, "base");
  EXPECT_EQ(model.frames[1].name, "rod");
  EXPECT_EQ(model.joint_name[0], "hinge");
  EXPECT_EQ(model.joint_type[1], JointType::kRevolute);
  EXPECT_EQ(model.joint_axis[1], Vector3::UnitY());
  EXPECT_DOUBLE_EQ(model.limits[0].lower, -3.1416);
  EXPECT_DOUBLE_EQ(model.limits[0].upper, 3.1416);
  EXPECT_DOUBLE_EQ(model.limits[0].velocity, 10.0);
  EXPECT_DOUBLE_EQ(model.limits[0].effort, 50.0);
  EXPECT_DOUBLE_EQ(model.mass_kg, 3.0);
  EXPECT_LT((model.inertia[1].com() - Vector3(0, 0, -0.5)).norm(), 1e-15);
}

TEST(RbdUrdfLoader, BranchedTreeMergesFixedLinksAndOrdersJointsDepthFirst) {
  const Model model = load_urdf_file(test_urdf("branched"));
  // Movable joints depth first, siblings by joint name (urdfdom's order).
  const std::vector<std::string> joints = {"a_hip",  "a_slide", "a_wheel",
                                           "b_neck", "b_eye",   "c_arm"};
  EXPECT_EQ(model.joint_name, joints);
  EXPECT_EQ(model.nbodies, 7);
  EXPECT_EQ(model.parent, (std::vector<int>{-1, 0, 1, 2, 0, 4, 0}));
  EXPECT_EQ(model.subtree_end, (std::vector<int>{7, 4, 4, 4, 6, 6, 7}));
  EXPECT_EQ(model.joint_type[2], JointType::kPrismatic);
  EXPECT_EQ(model.joint_type[3], JointType::kContinuous);
  EXPECT_EQ(model.joint_type[4], JointType::kContinuous);
  EXPECT_EQ(model.frames.size(), 11u);  // every link is a frame
  // The oblique axis is normalised; continuous joints have no position limits.
  EXPECT_LT((model.joint_axis[1] - Vector3(0.6, 0.0, 0.8)).norm(), 1e-15);
  EXPECT_TRUE(std::isinf(model.limits[2].lower) && std::isinf(model.limits[2].upper));
  EXPECT_DOUBLE_EQ(model.limits[2].effort, 5.0);
  EXPECT_TRUE(std::isinf(model.limits[3].effort));  // b_neck has no <limit>
  // imu (0.2 kg) is merged into the torso, slider_tip (0.1 kg) into the slider, and arm_weight
  // carries the whole mass of the massless 'arm'.
  EXPECT_NEAR(model.inertia[0].mass, 5.2, 1e-12);
  EXPECT_NEAR(model.inertia[2].mass, 0.6, 1e-12);
  EXPECT_NEAR(model.inertia[6].mass, 0.7, 1e-12);
  EXPECT_NEAR(model.mass_kg, 5.0 + 0.2 + 1.2 + 0.5 + 0.1 + 0.3 + 0.8 + 0.05 + 0.7, 1e-12);
  // The merged imu frame keeps its placement (origin 0.05 0.02 0.1 in the torso).
  const Frame& imu = model.frames[static_cast<std::size_t>(frame_index(model, "imu"))];
  EXPECT_EQ(imu.body, 0);
  EXPECT_LT((imu.placement.p - Vector3(0.05, 0.02, 0.1)).norm(), 1e-15);
  // arm_weight's centre of mass in the arm body: 0.05 along y, 0.2 below.
  EXPECT_LT((model.inertia[6].com() - Vector3(0.0, 0.05, -0.2)).norm(), 1e-14);
}

// Merging must be the parallel-axis theorem: the torso body's inertia about its centre of mass
// equals the sum computed directly from the two links.
TEST(RbdUrdfLoader, MergedInertiaIsTheRigidSumOfTheLinks) {
  const Model model = load_urdf_file(test_urdf("branched"));
  auto rpy = [](double r, double p, double y) {
    return (Eigen::AngleAxisd(y, Vector3::UnitZ()) * Eigen::AngleAxisd(p, Vector3::UnitY()) *
            Eigen::AngleAxisd(r, Vector3::UnitX()))
        .toRotationMatrix();
  };
  Matrix3 I_torso;
  I_torso << 0.08, 0.004, -0.002, 0.004, 0.06, 0.003, -0.002, 0.003, 0.05;
  const Matrix3 R_t = rpy(0.1, 0.2, -0.1);
  const Vector3 c_t(0.02, -0.01, 0.05);
  const Matrix3 R_imu = rpy(0, 0.3, 0);
  const Vector3 c_imu = Vector3(0.05, 0.02, 0.1) + R_imu * Vector3(0, 0, 0.01);
  const Matrix3 I_imu = Vector3(0.0002, 0.0002, 0.0003).asDiagonal();
  const double m = 5.2;
  const Vector3 c = (5.0 * c_t + 0.2 * c_imu) / m;
  auto shift = [](double mass, const Vector3& d) {
    return mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
  };
  const Matrix3 expected = R_t * I_torso * R_t.transpose() + shift(5.0, c_t - c) +
                           R_imu * I_imu * R_imu.transpose() + shift(0.2, c_imu - c);
  EXPECT_LT((model.inertia[0].com() - c).norm(), 1e-15);
  EXPECT_LT((model.inertia[0].inertia_about_com() - expected).norm(), 1e-15);
}

TEST(RbdUrdfLoader, MasslessRootIsMergedWithItsFixedChild) {
  const Model model = load_urdf_file(test_urdf("chain"));
  EXPECT_EQ(model.njoints, 7);
  EXPECT_EQ(model.frames[0].name, "base_footprint");
  EXPECT_EQ(model.frames[1].body, 0);  // base_link sits on the base body
  EXPECT_NEAR(model.inertia[0].mass, 4.0, 1e-12);
  EXPECT_EQ(model.frames.back().name, "tool0");
}

TEST(RbdUrdfLoader, Humanoids) {
  for (const auto& [name, dof] : {std::pair<std::string, int>{"hrp2", 30}, {"hrp2a", 32}}) {
    const std::string path = robot_urdf(name);
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    const Model model = load_urdf_file(path);
    EXPECT_EQ(model.njoints, dof) << name;
    EXPECT_EQ(model.nv, dof + 6);
    EXPECT_EQ(model.nq, dof + 7);
    EXPECT_GT(model.mass_kg, 50.0);
    EXPECT_LT(model.mass_kg, 70.0);
    for (const char* frame : {"r_sole", "l_sole", "r_hand", "l_hand"}) {
      EXPECT_GE(frame_index(model, frame), 0) << name << " has no " << frame;
    }
    for (const JointLimits& lim : model.limits) {
      EXPECT_LE(lim.lower, lim.upper);
      EXPECT_GT(lim.effort, 0.0);
    }
  }
}

std::string load_error(const std::string& name, const UrdfOptions& options = {}) {
  try {
    (void)load_urdf_file(test_urdf(name), options);
  } catch (const UrdfError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " loaded without an error";
  return {};
}

UrdfOptions massless(MasslessJoints policy) {
  UrdfOptions options;
  options.massless_joints = policy;
  return options;
}

// A moving link without mass: by default its joint is locked (a massless leaf chain); with
// massless_joints: error the message says which link, which joint, and that there is no
// <inertial> at all.
TEST(RbdUrdfLoaderErrors, MissingInertialOnAMovingLinkNamesTheLinkAndJoint) {
  EXPECT_THAT(load_error("bad_missing_inertial", massless(MasslessJoints::kError)),
              AllOf(HasSubstr("bad_missing_inertial.urdf:12:"), HasSubstr("link 'forearm'"),
                    HasSubstr("joint 'elbow'"), HasSubstr("it has no <inertial>"),
                    HasSubstr("massless_joints: lock")));
  const Model model = load_urdf_file(test_urdf("bad_missing_inertial"));
  EXPECT_EQ(model.njoints, 0);
  ASSERT_EQ(model.locked_joints.size(), 1u);
  EXPECT_EQ(model.locked_joints[0].name, "elbow");
  EXPECT_EQ(model.locked_joints[0].reason, LockReason::kMassless);
}

TEST(RbdUrdfLoaderErrors, LoopNamesBothJoints) {
  EXPECT_THAT(
      load_error("bad_loop"),
      AllOf(HasSubstr("bad_loop.urdf:11:"), HasSubstr("joint 'c_to_d'"), HasSubstr("link 'd'"),
            HasSubstr("joint 'b_to_d' (line 10)"), HasSubstr("loop")));
}

TEST(RbdUrdfLoaderErrors, UnknownJointTypeNamesTheJointAndType) {
  EXPECT_THAT(load_error("bad_joint_type"),
              AllOf(HasSubstr("bad_joint_type.urdf:6:"), HasSubstr("joint 'shoulder'"),
                    HasSubstr("unknown joint type 'spherical'")));
}

TEST(RbdUrdfLoaderErrors, UnsupportedJointTypesNameTheJoint) {
  EXPECT_THAT(load_error("bad_floating"),
              AllOf(HasSubstr("bad_floating.urdf:5:"), HasSubstr("joint 'free_joint'"),
                    HasSubstr("'floating' is not supported")));
  EXPECT_THAT(load_error("bad_planar"),
              AllOf(HasSubstr("joint 'plane_joint'"), HasSubstr("'planar' is not supported")));
  EXPECT_THAT(load_error("bad_unknown_type"),
              AllOf(HasSubstr("bad_unknown_type.urdf:5:"), HasSubstr("joint 'ball_joint'"),
                    HasSubstr("unknown joint type 'ball'")));
}

TEST(RbdUrdfLoaderErrors, BadMassesAndInertiasNameTheLink) {
  EXPECT_THAT(
      load_error("bad_inertia"),
      AllOf(HasSubstr("bad_inertia.urdf:7:"), HasSubstr("link 'lever' <inertial> <inertia>"),
            HasSubstr("not positive semi-definite"), HasSubstr("-0.01")));
  EXPECT_THAT(load_error("bad_mass"), AllOf(HasSubstr("link 'lever' <inertial> <mass>"),
                                            HasSubstr("expected a value >= 0, got -2")));
}

UrdfOptions strict_triangle() {
  UrdfOptions options;
  options.inertia_triangle = InertiaTriangle::kError;
  return options;
}

// Principal moments that break the triangle inequality are physically impossible but keep M
// positive definite: a warning by default (Romeo's right arm has them), an error on request.
TEST(RbdUrdfLoaderErrors, TriangleInequalityWarnsOrRefuses) {
  EXPECT_THAT(load_error("bad_triangle", strict_triangle()),
              AllOf(HasSubstr("bad_triangle.urdf:12:"), HasSubstr("link 'link1' <inertial>"),
                    HasSubstr("triangle inequality"), HasSubstr("0.05")));
  const Model model = load_urdf_file(test_urdf("bad_triangle"));
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_THAT(model.warnings[0], AllOf(HasSubstr("link 'link1'"), HasSubstr("triangle inequality"),
                                       HasSubstr("inertia_triangle: warn")));
}

// The checks run on the merged body: 'core' alone breaks the triangle inequality and, fixed to
// 'shell' at the same centre of mass, so does the merged body (0.02, 0.02, 0.06 kg m^2).
TEST(RbdUrdfLoaderErrors, MergedBodyInertiaIsChecked) {
  EXPECT_THAT(load_error("bad_merged_triangle", strict_triangle()),
              AllOf(HasSubstr("bad_merged_triangle.urdf:14: link 'shell'"),
                    HasSubstr("links fixed to it ('shell', 'core')"),
                    HasSubstr("triangle inequality"), HasSubstr("0.06")));
}

// A point mass on its joint axis: the body is valid, the mass matrix is not.
TEST(RbdUrdfLoaderErrors, PointMassOnTheJointAxisMakesMSingular) {
  EXPECT_THAT(
      load_error("bad_point_mass_on_axis"),
      AllOf(HasSubstr("bad_point_mass_on_axis.urdf:6: joint 'spin'"),
            HasSubstr("moving link 'weight'"), HasSubstr("mass matrix at q = 0 is singular"),
            HasSubstr("no inertia about its axis")));
}

TEST(RbdUrdfLoaderErrors, MimicOfAnUnknownJoint) {
  EXPECT_THAT(load_error("bad_mimic"),
              AllOf(HasSubstr("bad_mimic.urdf:5: joint 'follower' <mimic>"),
                    HasSubstr("no joint named 'leader'")));
}

TEST(RbdUrdfLoaderErrors, UnreadableAndMalformedFiles) {
  EXPECT_THROW((void)load_urdf_file(test_urdf("no_such_file")), UrdfError);
  EXPECT_THAT(
      [] {
        try {
          (void)load_urdf_string("<robot name='x'><link name='a'></robot>", "inline.urdf");
        } catch (const UrdfError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      AllOf(HasSubstr("inline.urdf:1:"), HasSubstr("malformed XML")));
  // urdfdom's own complaints are passed on: a revolute joint needs <limit>.
  const std::string no_limit =
      "<robot name='x'><link name='a'><inertial><mass value='1'/><inertia ixx='1' ixy='0' "
      "ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link><link name='b'><inertial><mass "
      "value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/></joint></robot>";
  try {
    (void)load_urdf_string(no_limit, "no_limit.urdf");
    ADD_FAILURE() << "a revolute joint without <limit> loaded";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("no_limit.urdf"), HasSubstr("urdfdom")));
  }
}

// MOTH_EXTRA_URDFS: colon-separated, empty entries dropped, the "|regularize" suffix kept with
// its path; an extra's test name is made of gtest's allowed characters and its position.
TEST(RbdTestModels, ExtraUrdfsAreSplitOnColonsAndNamedSafely) {
  const char* before = std::getenv(kExtraUrdfsVariable);
  const std::string saved = before != nullptr ? before : "";
  ASSERT_EQ(setenv(kExtraUrdfsVariable, ":/a/x.urdf::/b/ur5-robot.urdf|regularize:", 1), 0);
  EXPECT_THAT(extra_model_paths(),
              ::testing::ElementsAre("/a/x.urdf", "/b/ur5-robot.urdf|regularize"));
  EXPECT_TRUE(is_extra_model("/a/x.urdf"));
  EXPECT_FALSE(is_extra_model(test_urdf("hand")));
  const ::testing::TestParamInfo<std::string> extra("/b/ur5-robot.urdf|regularize", 11);
  EXPECT_EQ(model_label(extra), "extra_ur5_robot_11_regularize");
  const ::testing::TestParamInfo<std::string> fixture(test_urdf("hand"), 4);
  EXPECT_EQ(model_label(fixture), "hand");
  if (before != nullptr) {
    setenv(kExtraUrdfsVariable, saved.c_str(), 1);
  } else {
    unsetenv(kExtraUrdfsVariable);
  }
}

}  // namespace
}  // namespace moth::control::rbd::testing
