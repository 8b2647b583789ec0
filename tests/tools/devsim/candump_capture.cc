#include "tests/tools/devsim/candump_capture.h"

#include <cstdio>
#include <fstream>
#include <set>

#include "drivers/canopen/sync.h"

namespace moth::test::candump {
namespace {

constexpr std::uint32_t kSyncId = 0x080;
constexpr std::uint32_t kNmtId = 0x000;
constexpr std::uint8_t kOperational = 0x05;  // a heartbeat's state byte
constexpr std::size_t kMaxErrors = 20;

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool parse_hex(std::string_view text, std::uint32_t& out) {
  if (text.empty() || text.size() > 8) return false;
  out = 0;
  for (char c : text) {
    const int d = hex_digit(c);
    if (d < 0) return false;
    out = out * 16 + static_cast<std::uint32_t>(d);
  }
  return true;
}

bool parse_data(std::string_view text, std::size_t max, Frame& frame) {
  if (text.size() % 2 != 0 || text.size() / 2 > max) return false;
  frame.len = static_cast<std::uint8_t>(text.size() / 2);
  for (std::size_t i = 0; i < frame.len; ++i) {
    const int hi = hex_digit(text[2 * i]);
    const int lo = hex_digit(text[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    frame.data[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return true;
}

std::string hex_id(std::uint32_t id) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%03X", id);
  return text;
}

// What a per-cycle frame of the budget is, for the rules of the header.
enum class Role { kDrive, kAnswer, kHostCommand };

struct Expected {
  std::uint32_t id = 0;
  std::string name;
  std::size_t bytes = 0;
  bool fd = false;
  bool bit_rate_switch = false;
  Role role = Role::kDrive;
  bool carries_counter = false;  // the arm's state: byte 0 is the SYNC counter it answers
};

struct BusRules {
  std::vector<Expected> per_cycle;
  std::set<std::uint32_t> heartbeat_ids;
  std::map<std::uint32_t, std::string> configure_ids;  // id -> class
};

BusRules rules_for(const drivers::rig::RigLayout& rig, const drivers::can::BusBudget& budget,
                   std::size_t bus) {
  using drivers::rig::NodeKind;
  BusRules rules;
  rules.configure_ids[kNmtId] = "NMT";
  for (const drivers::rig::NodeSpec& node : rig.nodes) {
    if (node.bus != bus) continue;
    if (node.kind == NodeKind::kCia402Axis) {
      rules.configure_ids[0x600u + node.node_id] = "SDO request";
      rules.configure_ids[0x580u + node.node_id] = "SDO answer";
      rules.configure_ids[0x700u + node.node_id] = "boot-up/heartbeat";
    } else if (node.kind == NodeKind::kFtSensor) {
      rules.configure_ids[node.command_id] = "F/T command";
    }
  }
  for (const drivers::can::BudgetFrame& f : budget.frames) {
    if (f.id == kSyncId) continue;
    if (f.per_cycle < 1.0) {
      rules.heartbeat_ids.insert(f.id);
      continue;
    }
    Expected e;
    e.id = f.id;
    e.name = f.name;
    e.bytes = f.data_bytes;
    e.fd = f.fd;
    e.bit_rate_switch = f.bit_rate_switch;
    for (const drivers::rig::NodeSpec& node : rig.nodes) {
      if (node.bus != bus) continue;
      if (node.kind == NodeKind::kFtSensor &&
          (f.id == node.sample_ids[0] || f.id == node.sample_ids[1])) {
        e.role = Role::kAnswer;
      } else if (node.kind == NodeKind::kSlaveArm && f.id == 0x180u + node.node_id) {
        e.role = Role::kAnswer;
        e.carries_counter = true;
      } else if (node.kind == NodeKind::kSlaveArm && f.id == 0x200u + node.node_id) {
        e.role = Role::kHostCommand;
      }
    }
    rules.per_cycle.push_back(e);
  }
  return rules;
}

class Errors {
 public:
  explicit Errors(Report& report) : report_(report) {}
  void add(const std::string& text) {
    ++report_.error_count;
    if (report_.errors.size() < kMaxErrors) report_.errors.push_back(text);
  }

 private:
  Report& report_;
};

}  // namespace

bool parse_line(std::string_view line, std::string& interface, Frame& frame, std::string& error) {
  frame = Frame{};
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
  if (line.rfind("DROPCOUNT", 0) == 0) {
    error = "candump lost frames: " + std::string(line);
    return false;
  }
  const std::size_t a = line.find(' ');
  const std::size_t b = a == std::string_view::npos ? a : line.find(' ', a + 1);
  if (a == std::string_view::npos || b == std::string_view::npos || line.front() != '(' ||
      line[a - 1] != ')' || line.find(' ', b + 1) != std::string_view::npos) {
    error = "expected '(time) interface id#data', got '" + std::string(line) + "'";
    return false;
  }
  interface = std::string(line.substr(a + 1, b - a - 1));
  const std::string_view text = line.substr(b + 1);
  const std::size_t hash = text.find('#');
  std::uint32_t id = 0;
  if (hash == std::string_view::npos || (hash != 3 && hash != 8) ||
      !parse_hex(text.substr(0, hash), id)) {
    error = "expected a 3- or 8-digit hex id before '#', got '" + std::string(text) + "'";
    return false;
  }
  if (hash == 8) {
    frame.error = (id & drivers::can::kErrFlag) != 0;
    frame.extended = !frame.error;
    id &= drivers::can::kExtendedIdMask;
  }
  frame.id = id;
  std::string_view rest = text.substr(hash + 1);
  bool ok = true;
  if (!rest.empty() && rest.front() == '#') {
    const int flags = rest.size() >= 2 ? hex_digit(rest[1]) : -1;
    frame.fd = true;
    frame.bit_rate_switch = flags >= 0 && (flags & 1) != 0;
    ok = flags >= 0 && parse_data(rest.substr(2), 64, frame) &&
         drivers::can::is_fd_length(frame.len);
  } else if (!rest.empty() && (rest.front() == 'R' || rest.front() == 'r')) {
    frame.remote = true;
    ok = rest.size() <= 2;
  } else {
    ok = parse_data(rest, 8, frame);
  }
  if (!ok) {
    error = "malformed data in '" + std::string(text) + "'";
    return false;
  }
  return true;
}

bool read_capture(const std::string& path, std::vector<Frame>& frames, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::string line;
  std::string interface;
  std::string first_interface;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    Frame frame;
    std::string what;
    if (!parse_line(line, interface, frame, what)) {
      error = path + ":" + std::to_string(number) + ": " + what;
      return false;
    }
    if (first_interface.empty()) first_interface = interface;
    if (interface != first_interface) {
      error = path + ":" + std::to_string(number) + ": interface " + interface + ", the file's " +
              "first line has " + first_interface + " (one capture file per bus)";
      return false;
    }
    frames.push_back(frame);
  }
  return true;
}

Report check(const drivers::rig::RigLayout& rig, const std::vector<std::vector<Frame>>& buses,
             std::size_t run_cycles) {
  Report report;
  Errors errors(report);
  if (buses.size() != rig.buses.size()) {
    errors.add("rig '" + rig.name + "' has " + std::to_string(rig.buses.size()) + " buses, got " +
               std::to_string(buses.size()) + " captures");
    return report;
  }
  const std::vector<drivers::can::BusBudget> budgets = drivers::rig::budget_frames(rig);
  for (std::size_t b = 0; b < buses.size(); ++b) {
    const BusRules rules = rules_for(rig, budgets[b], b);
    BusReport bus;
    bus.name = rig.buses[b].name;
    bus.frames = buses[b].size();
    const std::string where = "bus " + bus.name;

    // Split into cycles: the frames before the first SYNC, then one list per SYNC.
    std::vector<Frame> before;
    std::vector<std::vector<Frame>> cycles;
    std::vector<std::uint8_t> counters;
    for (const Frame& f : buses[b]) {
      if (!f.extended && !f.error && !f.remote && f.id == kSyncId) {
        const std::uint8_t expected = counters.empty()
                                          ? std::uint8_t{1}
                                          : drivers::canopen::next_sync_counter(counters.back());
        const std::uint8_t counter = f.len == 1 ? f.data[0] : 0;
        if (f.len != 1 || f.fd || counter != expected) {
          errors.add(where + ", SYNC " + std::to_string(counters.size() + 1) + ": counter " +
                     std::to_string(counter) + " (" + std::to_string(f.len) +
                     " bytes), expected 1 byte " + std::to_string(expected));
        }
        counters.push_back(expected);
        cycles.emplace_back();
      } else if (cycles.empty()) {
        before.push_back(f);
      } else {
        cycles.back().push_back(f);
      }
    }
    bus.cycles = cycles.size();
    if (cycles.size() <= run_cycles) {
      errors.add(where + ": " + std::to_string(cycles.size()) + " SYNCs, expected the run's " +
                 std::to_string(run_cycles) + " after a bring-up of at least one");
      report.buses.push_back(bus);
      continue;
    }
    bus.bringup_cycles = cycles.size() - run_cycles;

    for (const Frame& f : before) {
      const auto known = rules.configure_ids.find(f.id);
      if (f.extended || f.error || f.fd || known == rules.configure_ids.end()) {
        errors.add(where + ", before the first SYNC: " + hex_id(f.id) +
                   " is no configure traffic (NMT, SDO, boot-up, F/T command)");
        continue;
      }
      ++bus.configure_frames[known->second];
    }

    // The answers the bring-up does not await: the j-th of an id answers SYNC j.
    std::vector<std::size_t> answered(rules.per_cycle.size(), 0);
    for (std::size_t c = 0; c < cycles.size(); ++c) {
      const bool run = c >= bus.bringup_cycles;
      const std::string at = where + ", cycle " + std::to_string(c + 1) + " (SYNC " +
                             std::to_string(counters[c]) + (run ? ", run" : ", bring-up") + ")";
      if (c == bus.bringup_cycles) {
        for (std::size_t e = 0; e < rules.per_cycle.size(); ++e) {
          if (rules.per_cycle[e].role == Role::kAnswer && answered[e] != bus.bringup_cycles) {
            errors.add(at + ": " + hex_id(rules.per_cycle[e].id) + " answered " +
                       std::to_string(answered[e]) + " of the bring-up's " +
                       std::to_string(bus.bringup_cycles) + " SYNCs before the run's first");
          }
        }
      }
      std::vector<std::size_t> count(rules.per_cycle.size(), 0);
      for (const Frame& f : cycles[c]) {
        if (!f.extended && !f.error && rules.heartbeat_ids.count(f.id) != 0) {
          if (f.len != 1 || f.data[0] != kOperational) {
            errors.add(at + ": heartbeat " + hex_id(f.id) + " not in state operational (0x05)");
          }
          ++bus.heartbeats[f.id];
          continue;
        }
        std::size_t e = 0;
        while (e < rules.per_cycle.size() && rules.per_cycle[e].id != f.id) ++e;
        if (f.extended || f.error || f.remote || e == rules.per_cycle.size()) {
          const auto known = rules.configure_ids.find(f.id);
          errors.add(at + ": unexpected " + (f.error ? "error frame " : "frame ") + hex_id(f.id) +
                     (known != rules.configure_ids.end() ? " (" + known->second + ")" : ""));
          continue;
        }
        const Expected& x = rules.per_cycle[e];
        ++count[e];
        if (f.len != x.bytes || f.fd != x.fd || (x.fd && f.bit_rate_switch != x.bit_rate_switch)) {
          errors.add(at + ": " + x.name + " " + hex_id(f.id) + ": " + std::to_string(f.len) +
                     " bytes" + (f.fd ? " FD" : "") + (f.bit_rate_switch ? " BRS" : "") +
                     ", the layout says " + std::to_string(x.bytes) + (x.fd ? " FD" : "") +
                     (x.bit_rate_switch ? " BRS" : ""));
        }
        if (x.role != Role::kAnswer) continue;
        const std::size_t j = answered[e]++;
        if (j >= counters.size() || j > c) {
          errors.add(at + ": " + x.name + " " + hex_id(f.id) + ": answer " + std::to_string(j + 1) +
                     " before its SYNC");
        } else if (x.carries_counter && (f.len < 1 || f.data[0] != counters[j])) {
          errors.add(at + ": " + x.name + " " + hex_id(f.id) + " answers SYNC " +
                     std::to_string(f.len < 1 ? 0 : f.data[0]) + ", expected " +
                     std::to_string(counters[j]));
        }
      }
      for (std::size_t e = 0; e < rules.per_cycle.size(); ++e) {
        const Expected& x = rules.per_cycle[e];
        std::size_t want = 1;
        if (!run && x.role == Role::kHostCommand) want = 0;
        if (!run && x.role == Role::kAnswer) continue;  // checked by order above
        if (count[e] != want) {
          errors.add(at + ": " + x.name + " " + hex_id(x.id) + " " + std::to_string(count[e]) +
                     " times, expected " + std::to_string(want));
        }
      }
    }
    report.buses.push_back(bus);
  }
  for (const BusReport& bus : report.buses) {
    if (bus.cycles != report.buses.front().cycles) {
      errors.add("bus " + bus.name + ": " + std::to_string(bus.cycles) + " SYNCs, bus " +
                 report.buses.front().name + ": " + std::to_string(report.buses.front().cycles));
    }
  }
  return report;
}

}  // namespace moth::test::candump
