#include "hil/dds/topic_monitor.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "hil/dds/qos.h"
#include "rt/core/cycle_clock.h"

namespace moth::hil::dds {
namespace {

std::string guid_hex(const dds_guid_t& g) {
  std::string s;
  char buf[3];
  for (unsigned char b : g.v) {
    std::snprintf(buf, sizeof buf, "%02x", b);
    s += buf;
  }
  return s;
}

constexpr int kBatch = 64;

}  // namespace

TopicMonitor::TopicMonitor(dds_entity_t participant, double rate_window_s)
    : participant_(participant), window_ns_(static_cast<std::int64_t>(rate_window_s * 1e9)) {
  publications_ =
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
}

TopicMonitor::~TopicMonitor() {
  for (auto& [name, e] : entries_) {
    if (e->reader > 0) dds_delete(e->reader);
  }
  if (publications_ > 0) dds_delete(publications_);
}

void TopicMonitor::set_echo(const std::string& name,
                            std::function<void(const MonitoredTopic&, const std::string&)> cb) {
  echo_topic_ = name;
  on_sample_ = std::move(cb);
}

void TopicMonitor::take_discovery() {
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(publications_, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& ep = *static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      const std::string key = guid_hex(ep.key);
      if (!infos[i].valid_data) {
        // A writer gone: the sample carries only its key.
        for (auto& [name, e] : entries_) {
          e->writer_keys.erase(key);
          e->info.writers = e->writer_keys.size();
        }
        continue;
      }
      if (ep.topic_name == nullptr || ep.type_name == nullptr) continue;
      auto& slot = entries_[ep.topic_name];
      if (!slot) {
        slot = std::make_unique<Entry>();
        MonitoredTopic& t = slot->info;
        t.dds_name = ep.topic_name;
        t.ros_name = ros_topic_of(t.dds_name);
        t.dds_type = ep.type_name;
        t.ros_type = ros_type_of(t.dds_type);
        slot->type = find_type_support(t.dds_type);
        t.known_type = slot->type != nullptr;
        dds_reliability_kind_t rel{};
        dds_duration_t blocking{};
        dds_durability_kind_t dur{};
        t.reliable =
            dds_qget_reliability(ep.qos, &rel, &blocking) && rel == DDS_RELIABILITY_RELIABLE;
        t.transient_local =
            dds_qget_durability(ep.qos, &dur) && dur == DDS_DURABILITY_TRANSIENT_LOCAL;
      }
      if (infos[i].instance_state == DDS_IST_ALIVE) {
        slot->writer_keys[key] = true;
      } else {
        slot->writer_keys.erase(key);
      }
      slot->info.writers = slot->writer_keys.size();
    }
    (void)dds_return_loan(publications_, samples, n);
    if (n < kBatch) return;
  }
}

void TopicMonitor::ensure_reader(Entry& e) {
  if (e.reader != 0 || e.type == nullptr) return;
  const dds_entity_t topic =
      dds_create_topic(participant_, e.type->descriptor, e.info.dds_name.c_str(), nullptr, nullptr);
  if (topic < 0) {
    e.reader = -1;
    return;
  }
  // Latched topics are read the way they are written, so a late monitor still gets the last
  // state; state streams best effort (which matches reliable writers too). A deep history lets
  // the samples between two polls all be counted.
  const UniqueQos qos(e.info.reliable && e.info.transient_local ? status_qos()
                                                                : state_stream_qos());
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 4096);
  e.reader = dds_create_reader(participant_, topic, qos.get(), nullptr);
  if (e.reader < 0) e.reader = -1;
}

void TopicMonitor::take_samples(Entry& e, std::int64_t now_ns) {
  if (e.reader <= 0) return;
  const bool echo =
      on_sample_ && (echo_topic_ == e.info.ros_name || echo_topic_ == e.info.dds_name);
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(e.reader, samples, infos, kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      ++e.info.samples;
      // The writer's stamps: a batch taken in one poll still spreads over the time it was sent.
      e.arrivals_ns.push_back(infos[i].source_timestamp);
      e.last_poll_with_data_ns = now_ns;
      if (i == n - 1 || echo) {
        e.info.latest = e.type->summary(samples[i]);
        if (echo) {
          e.info.latest_echo = e.type->echo(samples[i]);
          on_sample_(e.info, e.info.latest_echo);
        }
      }
    }
    (void)dds_return_loan(e.reader, samples, n);
    if (n < kBatch) break;
  }
  while (!e.arrivals_ns.empty() && e.arrivals_ns.back() - e.arrivals_ns.front() > window_ns_) {
    e.arrivals_ns.pop_front();
  }
}

void TopicMonitor::poll() {
  take_discovery();
  const std::int64_t now = rt::monotonic_now_ns();
  for (auto& [name, e] : entries_) {
    ensure_reader(*e);
    take_samples(*e, now);
    // Intervals over their span, among the newest samples within the window; a topic silent
    // for a whole window has rate 0.
    if (now - e->last_poll_with_data_ns > window_ns_) e->arrivals_ns.clear();
    if (e->arrivals_ns.size() >= 2) {
      const double span_s =
          1e-9 * static_cast<double>(e->arrivals_ns.back() - e->arrivals_ns.front());
      e->info.rate_hz = span_s > 0 ? static_cast<double>(e->arrivals_ns.size() - 1) / span_s : 0;
    } else {
      e->info.rate_hz = 0.0;
    }
  }
}

std::vector<MonitoredTopic> TopicMonitor::topics() const {
  std::vector<MonitoredTopic> out;
  for (const auto& [name, e] : entries_) out.push_back(e->info);
  std::sort(out.begin(), out.end(), [](const MonitoredTopic& a, const MonitoredTopic& b) {
    return a.ros_name < b.ros_name;
  });
  return out;
}

}  // namespace moth::hil::dds
