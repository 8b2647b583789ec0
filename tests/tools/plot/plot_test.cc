// moth plot on short stepped runs of every space HIL scenario and of a one- and a two-robot
// humanoid push/pull scenario: the thesis figures of each (Figs. 2.8-2.17, 3.5-3.15, 4.5-4.23)
// are written, listed on stdout, and are PNG files of the expected pixel size (960 x 720) and a
// plausible byte size for a line plot. A push/pull log missing a column a figure needs is bad
// input that names the column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

struct Result {
  int exit_code;
  std::string output;
};

Result run(const std::string& args) {
  FILE* pipe = popen((std::string(MOTH_EXE) + " " + args + " 2>&1").c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

uint32_t be32(const std::vector<uint8_t>& b, std::size_t at) {
  return (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) | (uint32_t{b[at + 2]} << 8) |
         b[at + 3];
}

struct Case {
  const char* scenario;
  std::vector<const char*> figures;
  const char* duration_s = "6";
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.scenario; }

class MothPlot : public ::testing::TestWithParam<Case> {};

TEST_P(MothPlot, WritesEachThesisFigureAsAPng) {
  const Case& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("moth-plot-test-" + std::string(c.scenario));
  fs::remove_all(dir);
  // Space HIL: 6 s, past HILS 2's 5 s delay, so the delayed virtual-arm signals are not all zero.
  // Push/pull: 0.3 s (ODE is slow under the sanitizers); every figure is drawn from any length.
  const Result r =
      run("run " + std::string(MOTH_SOURCE_DIR) + "/config/scenarios/" + c.scenario +
          ".yaml --clock stepped --duration " + c.duration_s + " -q --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Result p = run("plot " + dir.string());
  ASSERT_EQ(p.exit_code, 0) << p.output;
  for (const char* figure : c.figures) {
    const fs::path png = dir / (std::string(figure) + ".png");
    EXPECT_THAT(p.output, HasSubstr(png.string())) << "the path is printed";
    ASSERT_TRUE(fs::exists(png)) << png;
    std::ifstream in(png, std::ios::binary);
    const std::vector<uint8_t> b{std::istreambuf_iterator<char>(in),
                                 std::istreambuf_iterator<char>()};
    ASSERT_GT(b.size(), 33u);
    const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    EXPECT_TRUE(std::equal(signature, signature + 8, b.begin())) << png;
    EXPECT_EQ(std::string(b.begin() + 12, b.begin() + 16), "IHDR");
    EXPECT_EQ(be32(b, 16), 960u) << png;  // 6.4 in at 150 dpi
    EXPECT_EQ(be32(b, 20), 720u) << png;  // 4.8 in
    // A figure with axes, labels and curves: tens of kB; blank or broken output is far smaller.
    EXPECT_GT(b.size(), 20'000u) << png;
    EXPECT_LT(b.size(), 400'000u) << png;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    SpaceHil, MothPlot,
    ::testing::Values(Case{"hils-validity", {"fig2_08_velocity", "fig2_09_force"}},
                      Case{"ff-off", {"fig2_10_force_position"}},
                      Case{"ff-on", {"fig2_11_force_position"}},
                      Case{"hils1", {"fig2_12_forces", "fig2_13_positions"}},
                      Case{"hils1-3000kg", {"fig2_12_forces", "fig2_13_positions"}},
                      Case{"hils1-6000kg", {"fig2_12_forces", "fig2_13_positions"}},
                      Case{"hils2",
                           {"fig2_14_force_position", "fig2_15_reference_velocity",
                            "fig2_16_forces", "fig2_17_positions"}}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      std::string name = param_info.param.scenario;
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

INSTANTIATE_TEST_SUITE_P(
    Humanoid, MothPlot,
    ::testing::Values(Case{"push-1robot",
                           {"fig3_05_r_hand_forces", "fig3_06_l_hand_forces",
                            "fig3_07_r_foot_forces", "fig3_08_l_foot_forces",
                            "fig3_09_r_hand_torques", "fig3_10_l_hand_torques",
                            "fig3_11_r_foot_torques", "fig3_12_l_foot_torques",
                            "fig3_13_r_hand_positions", "fig3_14_l_hand_positions", "fig3_15_cond"},
                           "0.3"},
                      Case{"push-pull-2robots-qp",
                           {"fig4_05_transported_distance", "fig4_06_object_orientation",
                            "fig4_07_pull_r_foot_slip", "fig4_08_push_r_hand_forces",
                            "fig4_10_pull_r_hand_forces", "fig4_13_push_r_foot_forces",
                            "fig4_15_pull_r_foot_forces", "fig4_17_push_r_arm_torques",
                            "fig4_19_pull_r_arm_torques", "fig4_21_push_r_leg_torques",
                            "fig4_23_pull_r_leg_torques"},
                           "0.3"}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      std::string name = param_info.param.scenario;
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

TEST(MothPlotInput, APushPullLogMissingAColumnAFigureNeedsIsBadInputNamingIt) {
  const fs::path dir = fs::temp_directory_path() / "moth-plot-test-missing-column";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << R"({"scenario": "push-1robot", "kind": "push_pull"})"
                                      << "\n";
  // Fig. 3.5 needs push_f_r_hand_{x,y,z}_N: z is missing.
  std::ofstream(dir / "log.csv") << "cycle,time_s,push_f_r_hand_x_N,push_f_r_hand_y_N\n"
                                 << "0,0,1,2\n1,0.001,1,2\n";
  const Result p = run("plot " + dir.string());
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_THAT(p.output, HasSubstr("no column 'push_f_r_hand_z_N' (Fig. 3.5 needs it)"));
  EXPECT_FALSE(fs::exists(dir / "fig3_05_r_hand_forces.png")) << "nothing drawn";
  fs::remove_all(dir);
}

TEST(MothPlotInput, ARunWithoutThesisFiguresOrAMissingFolderIsBadInput) {
  const fs::path dir = fs::temp_directory_path() / "moth-plot-test-demo";
  fs::remove_all(dir);
  ASSERT_EQ(
      run("run " + std::string(MOTH_SOURCE_DIR) +
          "/config/scenarios/demo.yaml --clock stepped --duration 0.2 -q --out " + dir.string())
          .exit_code,
      0);
  const Result demo = run("plot " + dir.string());
  EXPECT_EQ(demo.exit_code, 2);
  EXPECT_THAT(demo.output, HasSubstr("scenario 'demo' has no thesis figure"));
  const Result missing = run("plot " + (dir / "nothing").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("summary.json: cannot read"));
  fs::remove_all(dir);
}

}  // namespace
