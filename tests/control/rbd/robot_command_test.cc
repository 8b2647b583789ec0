// `moth robot info FILE.urdf`: prints the model summary; a bad file prints the loader's error
// and exits non-zero (CLI::RuntimeError carries the exit status to main).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include "rbd_test_util.h"
#include "tools/cli/commands.h"

namespace moth::control::rbd::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Runs `moth robot info <path>`; returns the exit status and captures stdout and stderr.
int run_info(const std::string& path, std::string& out, std::string& err,
             const std::vector<std::string>& options = {}) {
  CLI::App app("moth");
  moth::cli::add_robot_command(app);
  std::vector<std::string> args(options.rbegin(), options.rend());  // CLI11 takes them reversed
  for (const char* a : {"", "info", "robot"}) args.push_back(*a != 0 ? a : path);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  int status = 0;
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    status = e.get_exit_code();
  }
  out = ::testing::internal::GetCapturedStdout();
  err = ::testing::internal::GetCapturedStderr();
  return status;
}

TEST(RbdRobotInfo, PrintsDofMassComLimitsAndFrames) {
  std::string out, err;
  ASSERT_EQ(run_info(test_urdf("double_pendulum"), out, err), 0) << err;
  EXPECT_THAT(out, AllOf(HasSubstr("robot 'double_pendulum'"), HasSubstr("DOF: 2 joints"),
                         HasSubstr("total mass: 3.500 kg"),
                         // (1.5 * -0.3 + 1.0 * -0.85) / 3.5 = -0.3714 m
                         HasSubstr("centre of mass at the zero pose: (0.0000, 0.0000, -0.3714)"),
                         HasSubstr("j1_shoulder"), HasSubstr("j2_elbow"), HasSubstr("-3.1416"),
                         HasSubstr("tip"), HasSubstr("fixed")));
}

TEST(RbdRobotInfo, HumanoidsLoad) {
  for (const char* name : {"hrp2", "hrp2a"}) {
    const std::string path = robot_urdf(name);
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    std::string out, err;
    EXPECT_EQ(run_info(path, out, err), 0) << err;
    EXPECT_THAT(out, HasSubstr(std::string("DOF: ") + (name == std::string("hrp2") ? "30" : "32")));
    EXPECT_THAT(out, AllOf(HasSubstr("r_sole"), HasSubstr("l_hand")));
  }
}

TEST(RbdRobotInfo, SaysWhichJointsAreLockedAndWhy) {
  std::string out, err;
  ASSERT_EQ(run_info(test_urdf("hand"), out, err), 0) << err;
  EXPECT_THAT(out, AllOf(HasSubstr("massless joints: lock, mimic joints: lock"),
                         HasSubstr("DOF: 3 joints"), HasSubstr("total mass: 1.800 kg"),
                         HasSubstr("locked joints (4: 2 mimic, 2 massless)"),
                         HasSubstr("mimic of 'finger_1' (q = 0.8 q_master + 0.1"),
                         HasSubstr("massless: nothing it moves has mass")));
  EXPECT_EQ(err, "");
}

TEST(RbdRobotInfo, MasslessAndMimicFlagsChooseTheTreatment) {
  std::string out, err;
  ASSERT_EQ(
      run_info(test_urdf("hand"), out, err, {"--massless", "regularize", "--mimic", "independent"}),
      0)
      << err;
  EXPECT_THAT(out,
              AllOf(HasSubstr("DOF: 7 joints"), HasSubstr("locked joints (0"),
                    HasSubstr("0.002 kg added by regularisation (2 massless bodies)"),
                    HasSubstr("regularised (massless) bodies (2), moved by: thumb_1 thumb_2")));
  EXPECT_THAT(err, AllOf(HasSubstr("warning: joint 'finger_2' mimics 'finger_1'"),
                         HasSubstr("warning: joint 'thumb_1' moves only massless links")));
  EXPECT_EQ(run_info(test_urdf("hand"), out, err, {"--massless", "error"}), 1);
  EXPECT_THAT(err, HasSubstr("its <inertial> has mass 0"));
  EXPECT_NE(run_info(test_urdf("hand"), out, err, {"--massless", "drop"}), 0);
}

TEST(RbdRobotInfo, BadFilePrintsTheLoaderErrorAndFails) {
  std::string out, err;
  EXPECT_EQ(run_info(test_urdf("bad_loop"), out, err), 1);
  EXPECT_THAT(
      err, AllOf(HasSubstr("moth robot info:"), HasSubstr("bad_loop.urdf:11:"), HasSubstr("loop")));
  EXPECT_EQ(run_info(test_urdf("missing_file"), out, err), 1);
  EXPECT_THAT(err, HasSubstr("cannot open"));
}

}  // namespace
}  // namespace moth::control::rbd::testing
