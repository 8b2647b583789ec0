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

// The README: "Exit status: 0 on success, 1 on a fault, 2 on bad input", for every bad input,
// CLI11's parse errors (105, 106, ...) included.
TEST(MothCli, EveryKindOfBadInputExitsTwo) {
  const Result none = run("");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  const Result missing = run("run /nonexistent/scenario.yaml --clock stepped");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output,
              HasSubstr("/nonexistent/scenario.yaml: cannot open the file (no such file)"));
  const Result clock = run("run " + kDemo + " --clock bogus");
  EXPECT_EQ(clock.exit_code, 2) << clock.output;
  EXPECT_THAT(clock.output, HasSubstr("--clock: bogus not in {stepped,realtime}"));
  const Result unknown = run("run " + kDemo + " --no-such-option");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  const Result check_missing = run("check-config /nonexistent/scenario.yaml");
  EXPECT_EQ(check_missing.exit_code, 2) << check_missing.output;
  EXPECT_EQ(run("run --help").exit_code, 0);
  EXPECT_EQ(run("check-config --help").exit_code, 0);
}

// Lines of `output` that are errors in the file:line:col form for `file`.
int error_lines(const std::string& output, const std::string& file) {
  std::istringstream in(output);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(file + ":", 0) == 0 && line.find(": ok (") == std::string::npos &&
        line.find(" error(s) (checked as") == std::string::npos) {
      ++n;
    }
  }
  return n;
}

TEST(MothCli, ADuplicateKeyIsRefusedByRunAndCheckConfig) {
  const std::string dir = temp_dir("duplicate");
  const std::string file = dir + "/dup.yaml";
  std::ofstream(file) << "kind: demo\nduration_s: 40\nplant: {mass_kg: 2.0}\nduration_s: 0.5\n";
  const std::string message = file +
                              ":4:1: duration_s: duplicate key 'duration_s' (first given at line "
                              "2; YAML keys must be unique)";
  const Result check = run("check-config " + file);
  EXPECT_EQ(check.exit_code, 2) << check.output;
  EXPECT_THAT(check.output, HasSubstr(message));
  EXPECT_EQ(error_lines(check.output, file), 1) << check.output;
  const Result r = run("run " + file + " --clock stepped --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(message));
}

TEST(MothCli, CheckConfigChecksStandaloneModelFilesAndSaysAsWhat) {
  const std::string config = std::string(MOTH_SOURCE_DIR) + "/config";
  const struct {
    const char* file;
    const char* as;
  } rows[] = {{"/payloads/payload-4500kg.yaml", "(checked as a payload file)"},
              {"/rig/tables.yaml", "(checked as a tables file)"},
              {"/rig/space-rig.yaml", "(checked as a rig file)"},
              {"/rig/slave-rig.yaml", "(checked as a slave rig file)"},
              {"/teleop/thesis-table-2.2.yaml", "(checked as a teleop gains file)"},
              {"/robots/hrp2.urdf", "(checked as a robot: 'hrp2', 30 joints"},
              {"/scenarios/hils2.yaml", "(checked as a scenario of kind space_hil, 8 tasks)"}};
  for (const auto& row : rows) {
    const Result r = run("check-config " + config + row.file);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr(config + row.file + ": ok " + row.as));
  }
  const std::string dir = temp_dir("standalone");
  std::ofstream(dir + "/payload.yaml") << "name: p\nmass_kg: .nan\ninertia_kgm2: [1, 1, 1]\n";
  const Result bad = run("check-config " + dir + "/payload.yaml");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(
      bad.output,
      HasSubstr(dir + "/payload.yaml:2:10: mass_kg: expected a positive number, got '.nan'"));
  EXPECT_THAT(bad.output, HasSubstr("1 error(s) (checked as a payload file)"));
  EXPECT_EQ(error_lines(bad.output, dir + "/payload.yaml"), 1) << bad.output;
  std::ofstream(dir + "/what.yaml") << "colour: blue\n";
  const Result unknown = run("check-config " + dir + "/what.yaml");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_THAT(unknown.output, HasSubstr("cannot tell what kind of file this is"));
}

TEST(MothCli, AMissingReferencedFileIsReportedAtItsKey) {
  const std::string dir = temp_dir("missing-ref");
  const std::string file = dir + "/cor.yaml";
  std::ofstream(file)
      << "kind: cor_collision\nduration_s: 1\npayload: {file: nowhere.yaml}\n"
         "contact: {natural_frequency_hz: 3}\ntables: {}\ncompensation: {mode: \"off\"}\n";
  const Result r = run("check-config " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(file + ":3:17: payload.file: cannot open '" + dir +
                                  "/nowhere.yaml' (no such file)"));
  EXPECT_EQ(error_lines(r.output, file), 1) << r.output;
}

// moth qp dump: a push/pull run's QPs as a .qpd per robot that moth qp bench replays to the
// recorded statuses; a scenario whose generators solve no QP is bad input.
TEST(MothQpDump, WritesAFilePerQpRobotThatReplays) {
  const std::string dir = temp_dir("qp-dump");
  const Result r = run("qp dump " + std::string(MOTH_SOURCE_DIR) +
                       "/config/scenarios/push-1robot.yaml --seconds 0.2 --first 2 --every 100 "
                       "--out " +
                       dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string file = dir + "/push-1robot-push.qpd";
  // Generator cycles 0 (configure) and 1, then 100 and 200.
  EXPECT_THAT(r.output, HasSubstr(file + ": 4 instances"));
  const Result bench = run("qp bench " + file);
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  EXPECT_THAT(bench.output, HasSubstr("4 compared"));
  EXPECT_THAT(bench.output, HasSubstr("status mismatches 0"));
  const Result pd = run("qp dump " + std::string(MOTH_SOURCE_DIR) +
                        "/config/scenarios/push-pull-2robots-pd.yaml --seconds 0.1 --out " + dir);
  EXPECT_EQ(pd.exit_code, 2) << pd.output;
  EXPECT_THAT(pd.output, HasSubstr("has no QP generator"));
}

// moth qp conflicts: the shipped two-robot dump's infeasible instances each get a conflict, and
// the named groups are tallied; a malformed --groups is bad input.
TEST(MothQpConflicts, NamesTheConflictingRowsOfARecordedDump) {
  const std::string file =
      std::string(MOTH_SOURCE_DIR) + "/tests/data/push-pull-2robots-qp-push.qpd";
  const Result r = run("qp conflicts " + file + " --groups hand=eq:0-7,joints=bound:0-31 --list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("6 instances"));
  // Generator cycles 1000 and 1500 of the six were recorded infeasible.
  EXPECT_THAT(r.output, HasSubstr("4 recorded optimal (skipped), 2 with a conflict, 0 feasible"));
  EXPECT_THAT(r.output, HasSubstr("share of the conflicts each group takes part in"));
  EXPECT_THAT(r.output, HasSubstr("instance 4: "));
  // --widen: how far the bounds fall short, with every constraint and with each group left out;
  // with every bound left out nothing is short.
  const Result widen =
      run("qp conflicts " + file + " --groups hand=eq:0-7,joints=bound:0-31 --widen");
  ASSERT_EQ(widen.exit_code, 0) << widen.output;
  EXPECT_THAT(widen.output, HasSubstr("bound widening that makes an instance feasible"));
  EXPECT_THAT(widen.output, HasSubstr("every constraint                  40.98 /      40.98 /"));
  EXPECT_THAT(widen.output,
              HasSubstr("without joints                        0 /          0 /          0 /"));
  const Result bad = run("qp conflicts " + file + " --groups hand=rows:0-7");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("kind \"rows\""));
}

}  // namespace

// moth busload: the shipped rig fits its budget on every bus; --json has the contract's keys in
// the rig's bus order; a rig over budget is exit 1 for busload and bad input for check-config.
TEST(MothCli, BusloadPrintsEveryBusWithinBudget) {
  const std::string rig = std::string(MOTH_SOURCE_DIR) + "/config/rig/space-rig.yaml";
  const Result text = run("busload " + rig);
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr("0x080      1     65     1.000     65.00  SYNC (counter)"));
  EXPECT_THAT(text.output, HasSubstr("0x201      6    115     1.000    115.00  xy_table.x RPDO1"));
  EXPECT_THAT(text.output, HasSubstr("load: 5.02 frames per cycle, 526.3 us per cycle = 52.6 %"));
  EXPECT_THAT(text.output, ::testing::Not(HasSubstr("OVER BUDGET")));
  const Result json = run("busload " + rig + " --json");
  EXPECT_EQ(json.exit_code, 0) << json.output;
  std::size_t at = 0;
  for (const char* bus : {"xy", "hexa-a", "hexa-b", "hexa-c", "slave"}) {
    const std::size_t found = json.output.find(std::string("{\"name\": \"") + bus + "\"", at);
    ASSERT_NE(found, std::string::npos) << bus << " after " << at << " in " << json.output;
    at = found;
  }
  EXPECT_THAT(json.output, HasSubstr("\"bitrate\": 1000000, \"data_bitrate\": 0, "
                                     "\"frames_per_cycle\": 5.02, \"busy_us_per_cycle\": 526.3, "
                                     "\"load_percent\": 52.63}"));
  // At 2 kHz the same frames take twice the share: over budget.
  const Result fast = run("busload " + rig + " --rate-hz 2000");
  EXPECT_EQ(fast.exit_code, 1) << fast.output;
  EXPECT_THAT(fast.output, HasSubstr("105.3 % (OVER BUDGET)"));
}

TEST(MothCli, CheckConfigRefusesARigOverBudget) {
  const std::string dir = temp_dir("busload");
  std::ofstream(dir + "/rig.yaml")
      << "name: crowded\nbuses:\n  - {name: one, bitrate_bps: 1000000}\ndevices:\n"
         "  xy_table: {axes: [{name: x, bus: one, node_id: 1}, {name: y, bus: one, node_id: 2}]}\n"
         "  ft_sensor: {bus: one, command_id: 0x064, sample_ids: [0x001, 0x002]}\n";
  const Result busload = run("busload " + dir + "/rig.yaml");
  EXPECT_EQ(busload.exit_code, 1) << busload.output;
  EXPECT_THAT(busload.output, HasSubstr("= 79.6 % (OVER BUDGET)"));
  const Result check = run("check-config " + dir + "/rig.yaml");
  EXPECT_EQ(check.exit_code, 2) << check.output;
  EXPECT_THAT(check.output, HasSubstr("bus 'one': worst-case load 79.6 % at 1000 Hz (7.02 frames "
                                      "per cycle) is over the budget of 60 %"));
  std::ofstream(dir + "/clash.yaml")
      << "buses:\n  - {name: a}\n  - {name: b}\ndevices:\n"
         "  xy_table: {axes: [{name: x, bus: a, node_id: 1}, {name: y, bus: a, node_id: 1}]}\n"
         "  slave_arm: {bus: c, node_id: 5}\n";
  const Result clash = run("check-config " + dir + "/clash.yaml");
  EXPECT_EQ(clash.exit_code, 2) << clash.output;
  EXPECT_THAT(clash.output, HasSubstr("devices.slave_arm.bus: expected one of the rig's buses (a, "
                                      "b), got 'c'"));
}

TEST(MothCli, CheckConfigNamesAClashingNodeIdOnce) {
  const std::string dir = temp_dir("busload-clash");
  std::ofstream(dir + "/rig.yaml")
      << "buses:\n  - {name: a}\ndevices:\n"
         "  xy_table: {axes: [{name: x, bus: a, node_id: 1}, {name: y, bus: a, node_id: 1}]}\n"
         "  ft_sensor: {bus: a, command_id: 0x181, sample_ids: [0x001, 0x002]}\n";
  const Result r = run("check-config " + dir + "/rig.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("devices.xy_table.axes[1]: xy_table.y: node id 1 on bus 'a' is "
                                  "already taken by xy_table.x"));
  EXPECT_THAT(r.output, HasSubstr("ft_sensor uses identifier 0x181 on bus 'a', already used by "
                                  "xy_table.x"));
  EXPECT_THAT(r.output, HasSubstr("2 error(s) (checked as a rig file)"));
}

// A delay file identified on another rig: a warning by default (console and summary.json),
// a refusal to start with --refuse-rig-mismatch (hil/space/rig_identity.h).
TEST(MothCli, DelayFileFromAnotherRigWarnsOrIsRefused) {
  const std::string dir = temp_dir("rig-mismatch");
  const std::string config = std::string(MOTH_SOURCE_DIR) + "/config";
  std::string text = read(config + "/scenarios/cor-compensated.yaml");
  for (std::size_t at = text.find("../"); at != std::string::npos; at = text.find("../", at))
    text.replace(at, 3, config + "/");
  text += "rig: {backend: direct}\n";  // plant/rig stepped without frames: another response
  std::ofstream(dir + "/cor-direct.yaml") << text;

  const Result warned = run("run " + dir +
                            "/cor-direct.yaml --clock stepped --duration 0.2 -q "
                            "--no-dds --out " +
                            dir + "/out");
  ASSERT_EQ(warned.exit_code, 0) << warned.output;
  EXPECT_THAT(warned.output, HasSubstr("moth run: warning [delay_record_rig_mismatch]: "));
  EXPECT_THAT(warned.output, HasSubstr("back-end simulated -> direct"));
  EXPECT_THAT(read(dir + "/out/summary.json"),
              HasSubstr("{\"key\": \"delay_record_rig_mismatch\", \"message\": "));

  const Result refused = run("run " + dir +
                             "/cor-direct.yaml --clock stepped --duration 0.2 -q "
                             "--no-dds --refuse-rig-mismatch --out " +
                             dir + "/refused");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("refused (--refuse-rig-mismatch)"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/refused/summary.json"));

  // The shipped scenario on its own rig: no warning.
  const Result clean = run("check-config " + config + "/scenarios/cor-compensated.yaml");
  EXPECT_EQ(clean.exit_code, 0) << clean.output;
  EXPECT_THAT(clean.output, ::testing::Not(HasSubstr("warning")));
}

TEST(MothStatics, PrintsTheFiguresAndRefusesAnotherKind) {
  const std::string dir = std::string(MOTH_SOURCE_DIR) + "/config/scenarios/";
  const Result r = run("statics " + dir + "push-pull-2robots-qp.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("object_breakaway_force_N: 1569.6"));
  EXPECT_THAT(r.output, HasSubstr("lift_for_friction_N: 412.0"));
  EXPECT_THAT(r.output, HasSubstr("push_tipping_force_N: "));
  EXPECT_THAT(r.output, HasSubstr("push_hand_moment_to_stand_Nm: "));
  EXPECT_THAT(r.output, HasSubstr("max_object_mass_to_stand_kg: 14.5"));
  EXPECT_THAT(r.output, HasSubstr("feet_hold: no"));
  const Result other = run("statics " + kDemo);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("not a push/pull scenario"));
  EXPECT_EQ(run("statics " + dir + "no-such-file.yaml").exit_code, 2);
  // check-config says it too, as a warning: the file is valid.
  const Result check = run("check-config " + dir + "push-pull-2robots-qp.yaml");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_THAT(check.output, HasSubstr("warning [push_pull_feet_cannot_hold]"));
}
