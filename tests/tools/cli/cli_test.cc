// The moth program end to end: exit codes, messages and output files, as a user sees them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using ::testing::HasSubstr;

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

Result run(const std::string& args) {
  const std::string command = std::string(MOTH_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("moth-cli-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kDemo = std::string(MOTH_SOURCE_DIR) + "/config/scenarios/demo.yaml";

TEST(MothCli, VersionAndHelp) {
  const Result v = run("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_THAT(v.output, HasSubstr("moth "));
  const Result h = run("--help");
  EXPECT_EQ(h.exit_code, 0);
  for (const char* cmd : {"run", "check-config", "bench", "qp", "robot"})
    EXPECT_THAT(h.output, HasSubstr(cmd));
}

TEST(MothCli, RunWritesSummaryAndLogAndExitsZero) {
  const std::string out = temp_dir("run");
  const Result r = run("run " + kDemo + " --clock stepped --duration 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("state      stopped"));
  EXPECT_THAT(r.output, HasSubstr("real-time factor"));
  EXPECT_THAT(r.output, HasSubstr("RT allocations 0"));
  const std::string summary = read(out + "/summary.json");
  EXPECT_THAT(summary, HasSubstr("\"state\": \"stopped\""));
  EXPECT_THAT(summary, HasSubstr("\"rt_allocations\": 0"));
  EXPECT_THAT(summary, HasSubstr("\"tracking_rms_m\""));
  EXPECT_THAT(read(out + "/log.csv"), HasSubstr("cycle,time_s,x_ref_m"));
}

TEST(MothCli, FaultExitsNonZeroAfterSafeStop) {
  const std::string dir = temp_dir("fault");
  std::ofstream(dir + "/fault.yaml") << "kind: demo\nduration_s: 3\nfault_at_s: 0.5\n";
  const Result r = run("run " + dir + "/fault.yaml --clock stepped --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("state      fault"));
  EXPECT_THAT(r.output, HasSubstr("fault at cycle 500 (t=0.500 s): controller: injected fault"));
  EXPECT_THAT(read(dir + "/out/summary.json"), HasSubstr("\"faults\": [\"fault at cycle 500"));
}

TEST(MothCli, CheckConfigReportsEveryErrorWithPosition) {
  const std::string dir = temp_dir("check");
  std::ofstream(dir + "/bad.yaml")
      << "kind: demo\nduration_s: -1\nplant:\n  mass_kg: heavy\n  mas: 1\n";
  const Result r = run("check-config " + dir + "/bad.yaml");
  EXPECT_EQ(r.exit_code, 2);  // bad input, as `moth run`
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:2:13: duration_s: expected a positive number, got -1"));
  EXPECT_THAT(r.output,
              HasSubstr("bad.yaml:4:12: plant.mass_kg: expected a positive number, got 'heavy'"));
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:5:3: plant.mas: unknown key 'mas'"));
  const Result ok = run("check-config " + kDemo);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(MothCli, BadScenarioExitsTwo) {
  const std::string dir = temp_dir("bad");
  std::ofstream(dir + "/syntax.yaml") << "kind: demo\nduration_s: [1\n";
  const Result r = run("run " + dir + "/syntax.yaml --clock stepped --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("YAML syntax error"));
}

TEST(MothCli, RunWithoutOutPicksAFreshFolderUnderRuns) {
  const std::string dir = temp_dir("default-out");
  const Result r = run("run " + kDemo + " --clock stepped --duration 0.1 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote      runs/demo-"));
}

}  // namespace
