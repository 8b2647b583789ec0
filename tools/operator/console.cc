#include "tools/operator/console.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/qos.h"
#include "hil/dds/topic_names.h"

namespace moth::tools::op {
namespace {

std::atomic<bool> g_terminate{false};
extern "C" void on_terminate(int /*signal*/) { g_terminate.store(true); }

// Raw mode for the lifetime of the object: no echo, no line buffering, no signal keys (Ctrl-C
// arrives as a byte and quits cleanly), no output post-processing ("\r\n" is written).
class RawTerminal {
 public:
  explicit RawTerminal(int fd) : fd_(fd) {
    if (tcgetattr(fd_, &saved_) != 0) {
      throw std::runtime_error("moth operator: standard input is not a terminal (run it in one)");
    }
    termios raw = saved_;
    cfmakeraw(&raw);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    if (tcsetattr(fd_, TCSANOW, &raw) != 0) {
      throw std::runtime_error("moth operator: cannot set the terminal to raw mode");
    }
  }
  ~RawTerminal() { tcsetattr(fd_, TCSANOW, &saved_); }
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

 private:
  int fd_;
  termios saved_{};
};

dds_entity_t check(dds_entity_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error("moth operator: " + what + ": " + dds_strretcode(e));
  return e;
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct Latest {
  bool seen = false;
  double v[6] = {};
  double stamp_s = 0.0;
  double received_s = 0.0;
  unsigned long long count = 0;
};

double stamp_of(const builtin_interfaces_msg_dds__Time_& t) { return t.sec + t.nanosec * 1e-9; }

// Takes every sample waiting and keeps the last one, through `copy` (sample -> 6 values).
template <typename Sample, typename Copy>
void take_latest(dds_entity_t reader, Latest& latest, Copy copy) {
  void* samples[16] = {};
  dds_sample_info_t infos[16];
  for (;;) {
    const int n = dds_take(reader, samples, infos, 16, 16);
    if (n <= 0) return;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* s = static_cast<const Sample*>(samples[i]);
      copy(*s, latest.v);
      latest.stamp_s = stamp_of(s->header.stamp);
      latest.received_s = wall_s();
      latest.seen = true;
      ++latest.count;
    }
    dds_return_loan(reader, samples, n);
  }
}

std::string line(const char* label, const Latest& l, const char* unit6[6], double now_s) {
  char buf[256];
  if (!l.seen) {
    std::snprintf(buf, sizeof(buf), "  %-7s (nothing received yet)", label);
    return buf;
  }
  std::snprintf(buf, sizeof(buf),
                "  %-7s x %+11.6f %-4s y %+11.6f %-4s z %+11.6f %-4s  stamp %.3f s  age %.2f s",
                label, l.v[0], unit6[0], l.v[1], unit6[1], l.v[2], unit6[2], l.stamp_s,
                now_s - l.received_s);
  std::string out = buf;
  std::snprintf(buf, sizeof(buf), "\r\n  %-7s x %+11.6f %-4s y %+11.6f %-4s z %+11.6f %-4s", "",
                l.v[3], unit6[3], l.v[4], unit6[4], l.v[5], unit6[5]);
  return out + buf;
}

class Console {
 public:
  explicit Console(const ConsoleOptions& o) : o_(o) {
    participant_ = check(dds_create_participant(o.domain, nullptr, nullptr),
                         "create participant (is the DDS configuration, --dds-config or "
                         "CYCLONEDDS_URI, readable and valid?)");
    hil::dds::UniqueQos stream(hil::dds::state_stream_qos());
    // The force is RELIABLE (KEEP_LAST 1, so a write never blocks): best-effort readers (the
    // run's) still match, and the zero force left behind on quitting reaches every reliable
    // reader before the participant goes, instead of being lost with the last UDP datagram.
    hil::dds::UniqueQos command(hil::dds::state_stream_qos());
    dds_qset_reliability(command.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    const auto topic = [&](const dds_topic_descriptor_t& d, const std::string& ros_name) {
      return check(dds_create_topic(participant_, &d, hil::dds::dds_topic_name(ros_name).c_str(),
                                    nullptr, nullptr),
                   "create topic " + ros_name);
    };
    writer_ =
        check(dds_create_writer(participant_,
                                topic(geometry_msgs_msg_dds__WrenchStamped__desc, o.wrench_topic),
                                command.get(), nullptr),
              "create writer " + o.wrench_topic);
    pose_ =
        check(dds_create_reader(participant_,
                                topic(geometry_msgs_msg_dds__PoseStamped__desc, o.slave_pose_topic),
                                stream.get(), nullptr),
              "create reader " + o.slave_pose_topic);
    twist_ = check(
        dds_create_reader(participant_,
                          topic(geometry_msgs_msg_dds__TwistStamped__desc, o.slave_twist_topic),
                          stream.get(), nullptr),
        "create reader " + o.slave_twist_topic);
    wrench_ = check(
        dds_create_reader(participant_,
                          topic(geometry_msgs_msg_dds__WrenchStamped__desc, o.slave_wrench_topic),
                          stream.get(), nullptr),
        "create reader " + o.slave_wrench_topic);
  }
  ~Console() { dds_delete(participant_); }

  int run() {
    RawTerminal raw(o_.in_fd);
    write_out("\x1b[?25l\x1b[2J");  // hide the cursor, clear
    const double period_s = 1.0 / o_.publish_rate_Hz;
    double next_publish = 0.0, next_draw = 0.0;
    KeyParser parser;
    bool quit = false;
    while (!quit && !g_terminate.load()) {
      pollfd p{o_.in_fd, POLLIN, 0};
      const int ready = poll(&p, 1, 5);
      bool changed = false;
      if (ready > 0 && (p.revents & (POLLIN | POLLHUP)) != 0) {
        char buf[64];
        const ssize_t n = read(o_.in_fd, buf, sizeof(buf));
        if (n == 0) quit = true;  // the terminal went away
        for (const Key& k :
             n > 0 ? parser.feed(buf, static_cast<std::size_t>(n)) : parser.flush()) {
          if (k.code == KeyCode::kChar && (k.ch == 'q' || k.ch == '\x03' || k.ch == '\x1b')) {
            quit = true;
          } else if (apply_key(o_.model, k, command_)) {
            changed = true;
            ++key_presses_;
          }
        }
      } else {
        for (const Key& k : parser.flush()) {
          if (k.code == KeyCode::kChar && k.ch == '\x1b') quit = true;
        }
      }
      const double now = wall_s();
      if (changed || now >= next_publish) {
        publish(now);
        next_publish = now + period_s;
      }
      take_latest<geometry_msgs_msg_dds__PoseStamped_>(
          pose_, pose_state_, [](const auto& s, double* v) {
            v[0] = s.pose.position.x, v[1] = s.pose.position.y, v[2] = s.pose.position.z;
            v[3] = s.pose.orientation.x, v[4] = s.pose.orientation.y, v[5] = s.pose.orientation.z;
          });
      take_latest<geometry_msgs_msg_dds__TwistStamped_>(
          twist_, twist_state_, [](const auto& s, double* v) {
            v[0] = s.twist.linear.x, v[1] = s.twist.linear.y, v[2] = s.twist.linear.z;
            v[3] = s.twist.angular.x, v[4] = s.twist.angular.y, v[5] = s.twist.angular.z;
          });
      take_latest<geometry_msgs_msg_dds__WrenchStamped_>(
          wrench_, wrench_state_, [](const auto& s, double* v) {
            v[0] = s.wrench.force.x, v[1] = s.wrench.force.y, v[2] = s.wrench.force.z;
            v[3] = s.wrench.torque.x, v[4] = s.wrench.torque.y, v[5] = s.wrench.torque.z;
          });
      if (changed || now >= next_draw) {
        draw(now);
        next_draw = now + 0.05;
      }
    }
    command_ = ForceCommand{};
    publish(wall_s());  // leave a zero force behind
    dds_wait_for_acks(writer_, DDS_SECS(1));
    write_out("\x1b[?25h\r\n");
    return 0;
  }

 private:
  void write_out(const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
      const ssize_t n = write(o_.out_fd, s.data() + done, s.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }

  void publish(double now_s) {
    geometry_msgs_msg_dds__WrenchStamped_ m{};
    m.header.stamp.sec = static_cast<int32_t>(now_s);
    m.header.stamp.nanosec = static_cast<uint32_t>((now_s - m.header.stamp.sec) * 1e9);
    m.header.frame_id = const_cast<char*>(o_.frame_id.c_str());
    m.wrench.force.x = command_.force_N[0];
    m.wrench.force.y = command_.force_N[1];
    m.wrench.force.z = command_.force_N[2];
    dds_write(writer_, &m);
    ++published_;
  }

  void draw(double now_s) {
    static const char* kPose[6] = {"m", "m", "m", "", "", ""};  // quaternion x y z
    static const char* kTwist[6] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
    static const char* kWrench[6] = {"N", "N", "N", "Nm", "Nm", "Nm"};
    char buf[256];
    std::string s = "\x1b[H";
    auto add = [&](const std::string& l) { s += l + "\x1b[K\r\n"; };
    add("moth operator: master force f_m on " + hil::dds::dds_topic_name(o_.wrench_topic));
    add("  Right/Left: +/-x   Up/Down: +/-y   PgUp/PgDn: +/-z   shift: large step   "
        "space: zero   q: quit");
    std::snprintf(buf, sizeof(buf), "  step %.3g N, shift %.3g N, limit +/-%.3g N, %.0f Hz",
                  o_.model.step_N, o_.model.large_step_N, o_.model.limit_N, o_.publish_rate_Hz);
    add(buf);
    add("");
    std::snprintf(buf, sizeof(buf), "commanded force   x %+8.2f N   y %+8.2f N   z %+8.2f N",
                  command_.force_N[0], command_.force_N[1], command_.force_N[2]);
    add(buf);
    std::snprintf(buf, sizeof(buf), "  keys %llu, samples published %llu", key_presses_,
                  published_);
    add(buf);
    add("");
    add("slave arm as received on earth (delayed):");
    add(line("pose", pose_state_, kPose, now_s));  // position, then orientation quaternion xyz
    add(line("twist", twist_state_, kTwist, now_s));
    add(line("wrench", wrench_state_, kWrench, now_s));
    s += "\x1b[J";
    write_out(s);
  }

  ConsoleOptions o_;
  dds_entity_t participant_ = 0, writer_ = 0, pose_ = 0, twist_ = 0, wrench_ = 0;
  ForceCommand command_;
  Latest pose_state_, twist_state_, wrench_state_;
  unsigned long long key_presses_ = 0, published_ = 0;
};

}  // namespace

int run_console(const ConsoleOptions& options) {
  if (!(options.publish_rate_Hz > 0.0)) throw std::invalid_argument("publish rate must be > 0");
  struct sigaction action {};
  action.sa_handler = on_terminate;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGHUP, &action, nullptr);
  Console console(options);
  return console.run();
}

}  // namespace moth::tools::op
