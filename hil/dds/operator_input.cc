#include "hil/dds/operator_input.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/qos.h"
#include "hil/dds/stamp.h"
#include "hil/dds/topic_names.h"
#include "moth_msgs/msg/OperatorInputStatus.h"
#include "rt/core/cycle_clock.h"

namespace moth::hil::dds {
namespace {

constexpr const char* kAxis[6] = {"force.x",  "force.y",  "force.z",
                                  "torque.x", "torque.y", "torque.z"};
constexpr std::uint64_t kLoggedOneByOne = 5;
constexpr std::int64_t kSummaryEveryNs = 1'000'000'000;
constexpr std::int64_t kStatusEveryNs = 100'000'000;  // at most 10 status samples a second
constexpr int kTakeBatch = 64;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void bump(std::atomic<std::uint64_t>& counter) {
  counter.store(counter.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
}

}  // namespace

const char* to_string(OperatorVerdict verdict) noexcept {
  switch (verdict) {
    case OperatorVerdict::kAccepted:
      return "accepted";
    case OperatorVerdict::kNotFinite:
      return "not finite";
    case OperatorVerdict::kOutOfBounds:
      return "out of bounds";
    case OperatorVerdict::kNotArmed:
      return "not armed";
  }
  return "?";
}

OperatorVerdict judge_operator_wrench(const double (&w)[6], rt::State state,
                                      const OperatorInputConfig& limits, std::string* why) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(w[i])) {
      if (why != nullptr) *why = std::string(kAxis[i]) + " is " + number(w[i]);
      return OperatorVerdict::kNotFinite;
    }
  }
  const double force = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double torque = std::sqrt(w[3] * w[3] + w[4] * w[4] + w[5] * w[5]);
  if (force > limits.max_force_N) {
    if (why != nullptr) {
      *why = "|force| = " + number(force) + " N > " + number(limits.max_force_N) + " N";
    }
    return OperatorVerdict::kOutOfBounds;
  }
  if (torque > limits.max_torque_Nm) {
    if (why != nullptr) {
      *why = "|torque| = " + number(torque) + " Nm > " + number(limits.max_torque_Nm) + " Nm";
    }
    return OperatorVerdict::kOutOfBounds;
  }
  if (state != rt::State::kArmed && state != rt::State::kRunning) {
    if (why != nullptr) *why = std::string("the executive is ") + rt::to_string(state);
    return OperatorVerdict::kNotArmed;
  }
  return OperatorVerdict::kAccepted;
}

OperatorInputSubscriber::OperatorInputSubscriber(dds_entity_t participant,
                                                 const OperatorInputConfig& config,
                                                 rt::Executive& executive)
    : config_(config), executive_(executive) {
  slot_.emplace(executive.inputs().writer<OperatorInput>(kOperatorInput));
  const std::string name = dds_topic_name(config.ros_name);
  const dds_entity_t topic = dds_create_topic(
      participant, &geometry_msgs_msg_dds__WrenchStamped__desc, name.c_str(), nullptr, nullptr);
  if (topic < 0) {
    throw std::runtime_error("dds: cannot create topic " + config.ros_name + " (" +
                             dds_strretcode(topic) + ")");
  }
  // Best effort matches every writer (a console's best-effort stream, a reliable one too); a
  // deeper history than the writers' KEEP_LAST 1 lets every sample of a burst be judged and
  // counted rather than silently replaced in the reader's cache.
  const UniqueQos qos(state_stream_qos());
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 256);
  reader_ = dds_create_reader(participant, topic, qos.get(), nullptr);
  if (reader_ < 0) {
    throw std::runtime_error("dds: cannot create a reader of " + config.ros_name + " (" +
                             dds_strretcode(reader_) + ")");
  }
  const UniqueQos latched(status_qos());
  const dds_entity_t status_topic =
      dds_create_topic(participant, &moth_msgs_msg_dds__OperatorInputStatus__desc,
                       "rt/moth/operator/status", nullptr, nullptr);
  status_writer_ = dds_create_writer(participant, status_topic, latched.get(), nullptr);
  if (status_topic < 0 || status_writer_ < 0) {
    throw std::runtime_error("dds: cannot create the writer of /moth/operator/status");
  }
  waitset_ = dds_create_waitset(participant);
  read_condition_ = dds_create_readcondition(reader_, DDS_ANY_STATE);
  if (waitset_ < 0 || read_condition_ < 0 ||
      dds_waitset_attach(waitset_, read_condition_, 0) != DDS_RETCODE_OK) {
    throw std::runtime_error("dds: cannot set up the operator input's waitset");
  }
}

OperatorInputSubscriber::~OperatorInputSubscriber() {
  stop_.store(true);
  if (thread_.joinable()) {
    dds_waitset_set_trigger(waitset_, true);
    thread_.join();
  }
  if (waitset_ > 0) dds_delete(waitset_);
}

void OperatorInputSubscriber::start() {
  publish_status();
  thread_ = std::thread([this] { thread_main(); });
}

void OperatorInputSubscriber::stop() {
  if (stopped_) return;
  stopped_ = true;
  stop_.store(true);
  if (thread_.joinable()) {
    dds_waitset_set_trigger(waitset_, true);
    thread_.join();
  }
  publish_status();
  slot_.reset();
}

OperatorInputCounts OperatorInputSubscriber::counts() const noexcept {
  OperatorInputCounts c;
  c.received = received_.load(std::memory_order_acquire);
  c.accepted = accepted_.load(std::memory_order_relaxed);
  c.rejected_not_finite = not_finite_.load(std::memory_order_relaxed);
  c.rejected_out_of_bounds = out_of_bounds_.load(std::memory_order_relaxed);
  c.rejected_not_armed = not_armed_.load(std::memory_order_relaxed);
  c.stale_timeouts = stale_timeouts_.load(std::memory_order_relaxed);
  c.stale = stale_.load(std::memory_order_relaxed);
  return c;
}

void OperatorInputSubscriber::thread_main() {
  // Wake at least four times per timeout, so zero force follows a silence within 1.25 timeouts.
  const dds_duration_t poll = std::min<dds_duration_t>(
      DDS_MSECS(50), static_cast<dds_duration_t>(config_.stale_timeout_s * 0.25e9));
  const auto timeout_ns = static_cast<std::int64_t>(config_.stale_timeout_s * 1e9);
  while (!stop_.load()) {
    (void)dds_waitset_wait(waitset_, nullptr, 0, poll);
    const std::int64_t now = rt::monotonic_now_ns();
    take_samples(now);
    if (any_accepted_ && !zero_written_ && now - last_accepted_ns_ > timeout_ns) {
      slot_->write(OperatorInput{}, now);
      zero_written_ = true;
      stale_.store(true, std::memory_order_relaxed);
      bump(stale_timeouts_);
      ++status_version_;
      std::fprintf(stderr,
                   "moth dds: operator input stale (nothing accepted for %.3f s): f_m = 0\n",
                   config_.stale_timeout_s);
    }
    if (unlogged_ > 0 && now - last_summary_ns_ >= kSummaryEveryNs) {
      std::fprintf(stderr, "moth dds: %llu more operator samples rejected (last: %s)\n",
                   static_cast<unsigned long long>(unlogged_), last_rejection_.c_str());
      unlogged_ = 0;
      last_summary_ns_ = now;
    }
    if (status_version_ != published_version_ && now - last_status_ns_ >= kStatusEveryNs) {
      publish_status();
      last_status_ns_ = now;
    }
  }
}

void OperatorInputSubscriber::take_samples(std::int64_t now_ns) {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  for (;;) {
    const dds_return_t n = dds_take(reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (n <= 0) return;
    const OperatorInput* newest = nullptr;
    OperatorInput accepted;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto& m = *static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[i]);
      const double w[6] = {m.wrench.force.x,  m.wrench.force.y,  m.wrench.force.z,
                           m.wrench.torque.x, m.wrench.torque.y, m.wrench.torque.z};
      ++status_version_;
      std::string why;
      const OperatorVerdict verdict = judge_operator_wrench(w, executive_.state(), config_, &why);
      if (verdict != OperatorVerdict::kAccepted) {
        reject(verdict, why, now_ns);
      } else {
        for (int k = 0; k < 6; ++k) accepted.master_force_N[k] = w[k];
        newest = &accepted;
        bump(accepted_);
      }
      // Counted last, with release: whoever reads received == n (counts() loads it first,
      // with acquire) also sees how each of those n samples was judged.
      received_.store(received_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    }
    (void)dds_return_loan(reader_, samples, n);
    if (newest != nullptr) {
      slot_->write(*newest, now_ns);
      last_accepted_ns_ = now_ns;
      any_accepted_ = true;
      zero_written_ = false;
      stale_.store(false, std::memory_order_relaxed);
    }
    if (n < kTakeBatch) return;
  }
}

void OperatorInputSubscriber::reject(OperatorVerdict verdict, const std::string& why,
                                     std::int64_t now_ns) {
  switch (verdict) {
    case OperatorVerdict::kNotFinite:
      bump(not_finite_);
      break;
    case OperatorVerdict::kOutOfBounds:
      bump(out_of_bounds_);
      break;
    case OperatorVerdict::kNotArmed:
      bump(not_armed_);
      break;
    case OperatorVerdict::kAccepted:
      break;
  }
  last_rejection_ = std::string(to_string(verdict)) + ": " + why;
  if (logged_ < kLoggedOneByOne) {
    ++logged_;
    std::fprintf(stderr, "moth dds: operator sample rejected (%s)%s\n", last_rejection_.c_str(),
                 logged_ == kLoggedOneByOne ? "; further rejections summarised once a second" : "");
    last_summary_ns_ = now_ns;
  } else {
    ++unlogged_;
  }
}

void OperatorInputSubscriber::publish_status() {
  moth_msgs_msg_dds__OperatorInputStatus_ m{};
  static char kEmpty[] = "";
  if (!stopped_) {
    last_time_s_ = static_cast<double>(executive_.stats().cycles.load()) *
                   static_cast<double>(executive_.config().period_ns) * 1e-9;
  }
  set_stamp(m.header, last_time_s_, kEmpty);
  const OperatorInputCounts c = counts();
  m.received = c.received;
  m.accepted = c.accepted;
  m.rejected_not_finite = c.rejected_not_finite;
  m.rejected_out_of_bounds = c.rejected_out_of_bounds;
  m.rejected_not_armed = c.rejected_not_armed;
  m.stale_timeouts = c.stale_timeouts;
  m.stale = c.stale;
  std::string last = last_rejection_;
  m.last_rejection = last.data();
  (void)dds_write(status_writer_, &m);
  published_version_ = status_version_;
}

}  // namespace moth::hil::dds
