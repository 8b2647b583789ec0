#include "tools/record/recorder.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "tools/mcap/writer.h"
#include "tools/record/csv_topic_writer.h"
#include "tools/record/known_types.h"
#include "tools/record/qos_profile_yaml.h"
#include "tools/record/ros2msg.h"

namespace moth::tools::record {
namespace {

constexpr uint32_t kTakeBatch = 256;

dds_entity_t check(dds_entity_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error("moth record: " + what + ": " + dds_strretcode(e));
  return e;
}

uint64_t wall_ns() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
}

struct Subscription {
  dds_entity_t reader = 0;
  std::string ros_type;
  uint16_t channel = 0;
  uint32_t sequence = 0;
  std::unique_ptr<CsvTopicWriter> csv;
  std::size_t result_index = 0;
};

class Recorder {
 public:
  explicit Recorder(const RecordOptions& o) : options_(o), mcap_(o.mcap_path) {
    if (!o.csv_dir.empty()) std::filesystem::create_directories(o.csv_dir);
    participant_ = check(dds_create_participant(o.domain, nullptr, nullptr),
                         "create participant (is the DDS configuration, --dds-config or "
                         "CYCLONEDDS_URI, readable and valid?)");
    publications_ =
        check(dds_create_reader(participant_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
              "read DCPSPublication");
    waitset_ = check(dds_create_waitset(participant_), "create waitset");
    attach(publications_);
  }
  ~Recorder() { dds_delete(participant_); }

  RecordResult run() {
    const auto start = std::chrono::steady_clock::now();
    std::vector<dds_attach_t> triggered(64);
    for (;;) {
      if (options_.stop != nullptr && options_.stop->load()) break;
      dds_duration_t wait = DDS_MSECS(100);  // bounds how late a stop request is seen
      if (options_.duration_s > 0) {
        const double left =
            options_.duration_s -
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (left <= 0) break;
        wait = std::min<dds_duration_t>(wait, static_cast<dds_duration_t>(left * 1e9) + 1);
      }
      dds_waitset_wait(waitset_, triggered.data(), triggered.size(), wait);
      discover();
      for (auto& [topic, sub] : subscriptions_) take(sub);
    }
    for (auto& [topic, sub] : subscriptions_) take(sub);  // what arrived during the last wait
    mcap_.finish();
    for (auto& [topic, sub] : subscriptions_) {
      if (sub.csv) result_.topics[sub.result_index].csv_dropped_values = sub.csv->dropped_values();
    }
    return result_;
  }

 private:
  void attach(dds_entity_t reader) {
    check(dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS), "set status mask");
    check(dds_waitset_attach(waitset_, reader, reader), "attach reader to the waitset");
  }

  void discover() {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    for (;;) {
      const int n = dds_take(publications_, samples, infos, 16, 16);
      if (n <= 0) return;
      for (int i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
        consider(ep->topic_name, ep->type_name, ep->qos);
      }
      dds_return_loan(publications_, samples, n);
    }
  }

  void consider(const std::string& topic, const std::string& type, const dds_qos_t* qos) {
    if (subscriptions_.count(topic) != 0 || skipped_.count(topic) != 0) return;
    auto skip = [&](const std::string& why) {
      skipped_.insert(topic);
      result_.skipped.push_back(topic + " (type " + type + "): " + why);
      std::fprintf(options_.log, "moth record: skipping %s (%s): %s\n", topic.c_str(), type.c_str(),
                   why.c_str());
    };
    if (topic.rfind("rt/", 0) != 0) return skip("not a ROS topic (no rt/ prefix)");
    const dds_topic_descriptor_t* desc = descriptor_for(type);
    const auto ros_type = ros_type_from_dds(type);
    if (desc == nullptr || !ros_type) return skip("moth has no idlc type for it");
    if (!has_msg_definition(*ros_type)) return skip("moth has no .msg definition for it");
    const std::string ros_topic = topic.substr(2);

    const dds_entity_t dds_topic =
        check(dds_create_topic(participant_, desc, topic.c_str(), nullptr, nullptr),
              "create topic " + topic);
    dds_reliability_kind_t reliability = DDS_RELIABILITY_BEST_EFFORT;
    dds_duration_t blocking = 0;
    dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
    dds_qget_reliability(qos, &reliability, &blocking);
    dds_qget_durability(qos, &durability);
    dds_qos_t* rq = dds_create_qos();
    dds_qset_reliability(rq, reliability, DDS_MSECS(100));
    dds_qset_durability(rq, durability == DDS_DURABILITY_VOLATILE ? DDS_DURABILITY_VOLATILE
                                                                  : DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(rq, DDS_HISTORY_KEEP_ALL, 0);
    const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(rq, 1, &xcdr1);
    const dds_entity_t reader = dds_create_reader(participant_, dds_topic, rq, nullptr);
    dds_delete_qos(rq);
    check(reader, "create reader for " + topic);
    attach(reader);

    auto schema = schemas_.find(*ros_type);
    if (schema == schemas_.end()) {
      schema =
          schemas_
              .emplace(*ros_type, mcap_.add_schema(*ros_type, "ros2msg", ros2msg_schema(*ros_type)))
              .first;
    }
    Subscription sub;
    sub.reader = reader;
    sub.ros_type = *ros_type;
    sub.channel = mcap_.add_channel(schema->second, ros_topic, "cdr",
                                    {{"offered_qos_profiles", offered_qos_profiles_yaml({qos})}});
    if (!options_.csv_dir.empty()) {
      sub.csv = std::make_unique<CsvTopicWriter>(
          (std::filesystem::path(options_.csv_dir) / csv_file_name(ros_topic)).string());
    }
    sub.result_index = result_.topics.size();
    result_.topics.push_back({ros_topic, *ros_type, 0, 0});
    std::fprintf(options_.log, "moth record: recording %s (%s)\n", ros_topic.c_str(),
                 ros_type->c_str());
    subscriptions_.emplace(topic, std::move(sub));
  }

  void take(Subscription& sub) {
    ddsi_serdata* data[kTakeBatch];
    dds_sample_info_t infos[kTakeBatch];
    for (;;) {
      const int n = dds_takecdr(sub.reader, data, kTakeBatch, infos, DDS_ANY_STATE);
      if (n <= 0) return;
      const uint64_t now = wall_ns();
      for (int i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          // The serialised form: the 4-byte encapsulation header and the CDR body, as received.
          const uint32_t size = ddsi_serdata_size(data[i]);
          buffer_.resize(size);
          ddsi_serdata_to_ser(data[i], 0, size, buffer_.data());
          const uint64_t sent = infos[i].source_timestamp > 0
                                    ? static_cast<uint64_t>(infos[i].source_timestamp)
                                    : now;
          mcap_.write_message(sub.channel, ++sub.sequence, now, sent, buffer_);
          ++result_.topics[sub.result_index].messages;
          ++result_.messages;
          if (sub.csv) {
            try {
              sub.csv->write(now, sent, flatten_cdr(sub.ros_type, buffer_));
            } catch (const std::invalid_argument& e) {
              if (result_.csv_decode_errors++ == 0) std::fprintf(options_.log, "%s\n", e.what());
            }
          }
        }
        ddsi_serdata_unref(data[i]);
      }
    }
  }

  RecordOptions options_;
  mcap::Writer mcap_;
  dds_entity_t participant_ = 0, publications_ = 0, waitset_ = 0;
  std::map<std::string, Subscription> subscriptions_;
  std::set<std::string> skipped_;
  std::map<std::string, uint16_t> schemas_;
  std::vector<uint8_t> buffer_;
  RecordResult result_;
};

}  // namespace

RecordResult record(const RecordOptions& options) {
  if (options.mcap_path.empty()) throw std::invalid_argument("moth record: --mcap FILE is needed");
  Recorder recorder(options);
  return recorder.run();
}

}  // namespace moth::tools::record
