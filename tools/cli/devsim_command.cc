// moth devsim --rig config/rig/NAME.yaml --can IF[,IF...] [--tables FILE] [--slave-rig FILE]
//
// The emulated rig (plant/devices/rig_emulator.h: eight CiA 402 drives, the F/T sensor and the
// slave arm in front of plant/rig's models) as its own process on SocketCAN, each device the
// CAN node it is on the real rig: the vcan stand-in for `moth run --can`. SYNC-driven: on each
// SYNC counter seen on every bus the devices latch what came before it, the physics advances
// one period and the answers go out; between SYNCs it only answers NMT, SDO and sends its
// heartbeats. It starts at rest at the rig's home and runs until SIGINT or SIGTERM.
// The models are the scenario's: --tables and --slave-rig (default: tables.yaml and
// slave-rig.yaml beside the rig file), with the emulated servo's transport delay 0.
// --inject KIND@TIME_S[:TARGET] (repeatable): a fault the emulated rig commits TIME_S after the
// run started (plant/devices/fault_injection.h; hil/space/fault_injection_spec.h for TARGET).
#include <poll.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/socketcan_transport.h"
#include "hil/config/reader.h"
#include "hil/config/rig_layout_reader.h"
#include "hil/config/slave_rig_reader.h"
#include "hil/config/tables_reader.h"
#include "hil/space/fault_injection_spec.h"
#include "hil/space/frame_rig_model.h"
#include "plant/devices/rig_emulator.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct DevsimArgs {
  std::string rig;
  std::vector<std::string> can;
  std::string tables;
  std::string slave_rig;
  std::vector<std::string> inject;
};

// Reads one model file with `read`; errors go to stderr as file:line:col lines.
template <class Read>
bool read_file(const std::string& path, Read read) {
  try {
    auto doc = hil::config::Document::load(path);
    hil::config::Map root = doc.root();
    read(root, doc);
    root.done();
    doc.throw_if_errors();
    return true;
  } catch (const hil::config::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    return false;
  }
}

int devsim(const DevsimArgs& args) {
  hil::FrameRigModel model;
  const std::filesystem::path dir = std::filesystem::path(args.rig).parent_path();
  const std::string tables = args.tables.empty() ? (dir / "tables.yaml").string() : args.tables;
  const std::string slave =
      args.slave_rig.empty() ? (dir / "slave-rig.yaml").string() : args.slave_rig;
  if (!read_file(args.rig,
                 [&](hil::config::Map& root, hil::config::Document&) {
                   hil::config::RigFile rig_file = hil::config::read_rig_file(root);
                   model.layout = std::move(rig_file.layout);
                   model.devices = rig_file.devices;
                 }) ||
      !read_file(tables,
                 [&](hil::config::Map& root, hil::config::Document& doc) {
                   model.tables = hil::config::read_tables(root, doc);
                 }) ||
      !read_file(slave, [&](hil::config::Map& root, hil::config::Document& doc) {
        model.slave_rig = hil::config::read_slave_rig(root, doc);
      })) {
    return 2;
  }
  if (args.can.size() != model.layout.buses.size()) {
    std::fprintf(stderr, "moth devsim: --can: rig '%s' has %zu buses, got %zu interfaces\n",
                 model.layout.name.c_str(), model.layout.buses.size(), args.can.size());
    return 2;
  }
  std::vector<plant::InjectedFault> faults;
  for (const std::string& spec : args.inject) {
    try {
      faults.push_back(hil::parse_injection(model.layout, spec));
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "moth devsim: %s\n", e.what());
      return 2;
    }
  }
  std::stable_sort(faults.begin(), faults.end(),
                   [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  bool with_arm = !hil::nodes_of(model.layout, "ft_sensor").empty() &&
                  !hil::nodes_of(model.layout, "slave_arm").empty();
  std::vector<std::unique_ptr<drivers::can::SocketCanTransport>> transports;
  std::vector<drivers::can::Transport*> buses;
  std::vector<pollfd> fds;
  std::unique_ptr<plant::RigEmulator> emulator;
  try {
    for (std::size_t b = 0; b < args.can.size(); ++b) {
      drivers::can::SocketCanOptions options;
      options.interface = args.can[b];
      options.fd_frames = model.layout.buses[b].timing.data_bps > 0;
      transports.push_back(std::make_unique<drivers::can::SocketCanTransport>(options));
      buses.push_back(transports.back().get());
      fds.push_back({transports.back()->fd(), POLLIN, 0});
    }
    emulator = std::make_unique<plant::RigEmulator>(hil::rig_emulator_model(model, with_arm), buses,
                                                    1.0 / model.layout.rate_hz);
    emulator->power_on(control::Pose6::Zero(), monotonic_ns());
    emulator->set_injected_faults(faults);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moth devsim: %s\n", e.what());
    return 2;
  }
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::fprintf(stderr, "moth devsim: rig '%s' on %zu buses, waiting for SYNC\n",
               model.layout.name.c_str(), buses.size());
  std::size_t reported = 0;
  while (!g_stop) {
    const timespec timeout{0, 10'000'000};  // 10 ms: heartbeats, and the stop flag
    (void)ppoll(fds.data(), fds.size(), &timeout, nullptr);
    emulator->service(monotonic_ns());
    while (reported < emulator->injected_fired()) {
      std::fprintf(stderr, "moth devsim: injected %s at run step %llu\n",
                   plant::to_string(faults[reported].kind),
                   static_cast<unsigned long long>(emulator->last_injection_step()));
      ++reported;
    }
  }
  std::fprintf(stderr, "moth devsim: stopped after %llu physics steps%s%s\n",
               static_cast<unsigned long long>(emulator->steps()),
               emulator->faulted() ? "; fault: " : "", emulator->fault_reason());
  return 0;
}

}  // namespace

void add_devsim_command(CLI::App& app) {
  auto args = std::make_shared<DevsimArgs>();
  CLI::App* cmd = app.add_subcommand(
      "devsim", "The emulated rig as its own process on SocketCAN (the vcan stand-in)");
  cmd->add_option("--rig", args->rig, "Rig file (config/rig/NAME.yaml)")->required();
  cmd->add_option("--can", args->can, "One interface per bus, in the rig file's bus order")
      ->delimiter(',')
      ->required();
  cmd->add_option("--tables", args->tables, "Tables model (default: tables.yaml beside --rig)");
  cmd->add_option("--slave-rig", args->slave_rig,
                  "Slave rig model (default: slave-rig.yaml beside --rig)");
  cmd->add_option("--inject", args->inject,
                  "A fault to commit: KIND@TIME_S[:TARGET], KIND one of " +
                      plant::injected_fault_kinds() +
                      "; TARGET a drive (xy_table.x, hexa_table.arm3) or, for bus_off, a bus");
  cmd->callback([args] {
    const int status = devsim(*args);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace moth::cli
