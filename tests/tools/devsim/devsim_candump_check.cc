// devsim_candump_check RIG_FILE RUN_CYCLES CAPTURE... : checks the `candump -L` captures of a
// two-process run, one file per bus in the rig file's bus order, against the rig's layout
// (candump_capture.h says what is checked). Prints per bus what it found; exit 0 when the
// captures match, 1 when they do not, 2 on bad input. Run by hils1_two_process_vcan.sh.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hil/config/reader.h"
#include "hil/config/rig_layout_reader.h"
#include "tests/tools/devsim/candump_capture.h"

int main(int argc, char** argv) {
  using namespace moth;
  if (argc < 4) {
    std::fprintf(stderr, "usage: devsim_candump_check RIG_FILE RUN_CYCLES CAPTURE...\n");
    return 2;
  }
  drivers::rig::RigLayout rig;
  try {
    auto doc = hil::config::Document::load(argv[1]);
    hil::config::Map root = doc.root();
    rig = hil::config::read_rig_layout(root);
    root.done();
    doc.throw_if_errors();
  } catch (const hil::config::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    return 2;
  }
  char* end = nullptr;
  const unsigned long run_cycles = std::strtoul(argv[2], &end, 10);
  if (end == argv[2] || *end != '\0' || run_cycles == 0) {
    std::fprintf(stderr,
                 "devsim_candump_check: RUN_CYCLES: expected a positive integer, got '%s'\n",
                 argv[2]);
    return 2;
  }
  std::vector<std::vector<test::candump::Frame>> buses;
  for (int i = 3; i < argc; ++i) {
    std::string error;
    buses.emplace_back();
    if (!test::candump::read_capture(argv[i], buses.back(), error)) {
      std::fprintf(stderr, "devsim_candump_check: %s\n", error.c_str());
      return 2;
    }
  }
  const test::candump::Report report = test::candump::check(rig, buses, run_cycles);
  for (const test::candump::BusReport& bus : report.buses) {
    std::printf("candump %-7s %7zu frames, %zu SYNCs (%zu bring-up, %lu run)", bus.name.c_str(),
                bus.frames, bus.cycles, bus.bringup_cycles, run_cycles);
    std::printf("; before the first SYNC:");
    for (const auto& [what, n] : bus.configure_frames) std::printf(" %s %zu,", what.c_str(), n);
    std::printf(" heartbeats:");
    for (const auto& [id, n] : bus.heartbeats) std::printf(" 0x%03X x%zu", id, n);
    std::printf("\n");
  }
  for (const std::string& e : report.errors) std::fprintf(stderr, "candump: %s\n", e.c_str());
  if (report.error_count > report.errors.size()) {
    std::fprintf(stderr, "candump: ... %zu errors in all\n", report.error_count);
  }
  if (report.error_count != 0) return 1;
  std::printf("candump: every bus's frames match rig '%s' cycle by cycle\n", rig.name.c_str());
  return 0;
}
