// The wire types through a real Cyclone DDS domain on the loopback interface, one process, two
// participants: what a ROS 2 tool discovering moth would see (type names and QoS in the built-in
// DCPSPublication topic), the serialised bytes a reader gets, and the values round-tripping.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/qos.h"
#include "hil/dds/topic_names.h"
#include "moth_msgs/msg/ExecutiveState.h"
#include "wrench_stamped_bytes.h"

#if defined(__SANITIZE_THREAD__)
// libddsc is not built with TSan: its threads (recv, tev, gc, dq.builtins) hand buffers to each
// other through atomics and fences TSan does not see, so it reports races between two Cyclone
// threads, inside libddsc only (buffer reuse after recvmsg, a free after sendmsg). Those reports
// say nothing about moth; a race between moth's code and Cyclone's threads would also be hidden,
// which TSan could not judge reliably anyway without an instrumented libddsc.
extern "C" const char* __tsan_default_suppressions() { return "race:libddsc.so\n"; }
#endif

namespace moth::hil::dds {
namespace {

// Loopback only, no multicast (lo has none), unicast discovery to this host's own ports. The
// participant index must be fixed ("auto") for a unicast peer to know which port to reach.
constexpr const char* kLoopbackConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "</Discovery></Domain></CycloneDDS>";

// Each gtest case runs as its own ctest process, possibly in parallel with the others: a domain
// id per process keeps their discovery apart. (A collision would only let a twin process's
// identical sample or writer through; the checks below do not depend on that.) Cyclone's port
// mapping (7400 + 250 * id) bounds ids to <= 232.
dds_domainid_t test_domain_id() { return 1 + static_cast<dds_domainid_t>(getpid() % 200); }

// Discovery and delivery run on Cyclone's threads; 10 s is far above the milliseconds they take
// on loopback, so only a real failure (no match, nothing delivered) runs into it.
bool wait_until(const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

class DdsLoopback : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = dds_create_domain(test_domain_id(), kLoopbackConfig);
    ASSERT_GT(domain_, 0) << dds_strretcode(domain_);
    publisher_ = dds_create_participant(test_domain_id(), nullptr, nullptr);
    ASSERT_GT(publisher_, 0) << dds_strretcode(publisher_);
    subscriber_ = dds_create_participant(test_domain_id(), nullptr, nullptr);
    ASSERT_GT(subscriber_, 0) << dds_strretcode(subscriber_);
  }
  void TearDown() override {
    if (domain_ > 0) dds_delete(domain_);  // deletes the participants and all below them
  }

  static dds_entity_t topic(dds_entity_t participant, const dds_topic_descriptor_t& type,
                            const char* ros_name) {
    return dds_create_topic(participant, &type, dds_topic_name(ros_name).c_str(), nullptr, nullptr);
  }
  // Waits until the writer has matched `readers` readers.
  // A state-stream writer and reader of /moth/hil/wrench on the two participants, matched.
  void wrench_pair(dds_entity_t& writer, dds_entity_t& reader) {
    const UniqueQos qos(state_stream_qos());
    writer = dds_create_writer(
        publisher_,
        topic(publisher_, geometry_msgs_msg_dds__WrenchStamped__desc, "/moth/hil/wrench"),
        qos.get(), nullptr);
    reader = dds_create_reader(
        subscriber_,
        topic(subscriber_, geometry_msgs_msg_dds__WrenchStamped__desc, "/moth/hil/wrench"),
        qos.get(), nullptr);
    ASSERT_GT(writer, 0) << dds_strretcode(writer);
    ASSERT_GT(reader, 0) << dds_strretcode(reader);
    ASSERT_TRUE(matched(writer, 1));
  }

  static bool matched(dds_entity_t writer, uint32_t readers) {
    return wait_until([&] {
      dds_publication_matched_status_t status{};
      return dds_get_publication_matched_status(writer, &status) == DDS_RETCODE_OK &&
             status.current_count == readers;
    });
  }

  dds_entity_t domain_ = 0;
  dds_entity_t publisher_ = 0;
  dds_entity_t subscriber_ = 0;
};

// What `ros2 topic list -t` / Foxglove learn from discovery: name, type name and QoS of each
// writer, read back from the built-in DCPSPublication topic.
TEST_F(DdsLoopback, DiscoveryShowsRosNamesAndQos) {
  const UniqueQos state_qos(state_stream_qos());
  const UniqueQos latched_qos(status_qos());
  const dds_entity_t wrench_writer = dds_create_writer(
      publisher_, topic(publisher_, geometry_msgs_msg_dds__WrenchStamped__desc, "/moth/hil/wrench"),
      state_qos.get(), nullptr);
  ASSERT_GT(wrench_writer, 0) << dds_strretcode(wrench_writer);
  const dds_entity_t state_writer = dds_create_writer(
      publisher_,
      topic(publisher_, moth_msgs_msg_dds__ExecutiveState__desc, "/moth/hil/executive_state"),
      latched_qos.get(), nullptr);
  ASSERT_GT(state_writer, 0) << dds_strretcode(state_writer);
  dds_guid_t wrench_guid{};
  dds_guid_t state_guid{};
  ASSERT_EQ(dds_get_guid(wrench_writer, &wrench_guid), DDS_RETCODE_OK);
  ASSERT_EQ(dds_get_guid(state_writer, &state_guid), DDS_RETCODE_OK);

  // Read from the other participant, as a tool would.
  const dds_entity_t publications =
      dds_create_reader(subscriber_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  ASSERT_GT(publications, 0) << dds_strretcode(publications);

  struct Seen {
    bool found = false;
    std::string topic_name, type_name;
    dds_reliability_kind_t reliability{};
    dds_history_kind_t history{};
    int32_t depth = 0;
    dds_durability_kind_t durability{};
    uint32_t representations = 0;
    dds_data_representation_id_t representation = -1;
  };
  Seen wrench, state;
  auto record = [](const dds_builtintopic_endpoint_t& e, Seen& seen) {
    seen.found = true;
    seen.topic_name = e.topic_name;
    seen.type_name = e.type_name;
    dds_duration_t blocking{};
    dds_qget_reliability(e.qos, &seen.reliability, &blocking);
    dds_qget_history(e.qos, &seen.history, &seen.depth);
    dds_qget_durability(e.qos, &seen.durability);
    dds_data_representation_id_t* values = nullptr;
    if (dds_qget_data_representation(e.qos, &seen.representations, &values)) {
      if (seen.representations > 0) seen.representation = values[0];
      dds_free(values);
    }
  };
  ASSERT_TRUE(wait_until([&] {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(publications, samples, infos, 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto& e = *static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      if (std::memcmp(&e.key, &wrench_guid, sizeof e.key) == 0) record(e, wrench);
      if (std::memcmp(&e.key, &state_guid, sizeof e.key) == 0) record(e, state);
    }
    if (n > 0) dds_return_loan(publications, samples, n);
    return wrench.found && state.found;
  }));

  EXPECT_EQ(wrench.topic_name, "rt/moth/hil/wrench");
  EXPECT_EQ(wrench.type_name, "geometry_msgs::msg::dds_::WrenchStamped_");
  EXPECT_EQ(wrench.reliability, DDS_RELIABILITY_BEST_EFFORT);
  EXPECT_EQ(wrench.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(wrench.depth, 1);
  EXPECT_EQ(wrench.durability, DDS_DURABILITY_VOLATILE);
  EXPECT_EQ(wrench.representations, 1u);
  EXPECT_EQ(wrench.representation, DDS_DATA_REPRESENTATION_XCDR1);

  EXPECT_EQ(state.topic_name, "rt/moth/hil/executive_state");
  EXPECT_EQ(state.type_name, "moth_msgs::msg::dds_::ExecutiveState_");
  EXPECT_EQ(state.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(state.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(state.depth, 1);
  EXPECT_EQ(state.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(state.representation, DDS_DATA_REPRESENTATION_XCDR1);
}

// A state stream is best effort: a sample written before discovery completed may be dropped, so
// write again until one arrives (each write is the same sample, so any one of them will do).
template <typename Take>
bool write_until_received(dds_entity_t writer, const void* sample, Take take) {
  return wait_until([&] {
    if (dds_write(writer, sample) != DDS_RETCODE_OK) return false;
    return take();
  });
}

TEST_F(DdsLoopback, WrenchStampedRoundTrips) {
  dds_entity_t writer = 0;
  dds_entity_t reader = 0;
  ASSERT_NO_FATAL_FAILURE(wrench_pair(writer, reader));

  const auto sent = test::sample_wrench_stamped();
  geometry_msgs_msg_dds__WrenchStamped_ got{};
  std::string got_frame;
  ASSERT_TRUE(write_until_received(writer, &sent, [&] {
    void* samples[1] = {};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
    const bool ok = n == 1 && info.valid_data;
    if (ok) {
      got = *static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[0]);
      got_frame = got.header.frame_id;
      got.header.frame_id = nullptr;  // points into the loan returned below
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    return ok;
  }));
  // Exact: CDR carries the IEEE-754 bits unchanged.
  EXPECT_EQ(got.header.stamp.sec, 12);
  EXPECT_EQ(got.header.stamp.nanosec, 345u);
  EXPECT_EQ(got_frame, "ft");
  EXPECT_EQ(got.wrench.force.x, 1.0);
  EXPECT_EQ(got.wrench.force.y, 2.0);
  EXPECT_EQ(got.wrench.force.z, 3.0);
  EXPECT_EQ(got.wrench.torque.x, 4.0);
  EXPECT_EQ(got.wrench.torque.y, 5.0);
  EXPECT_EQ(got.wrench.torque.z, 6.0);
}

// The serialised form the reader holds (dds_takecdr: no deserialisation) is the encapsulation
// header followed by the hand-computed XCDR1 body: the bytes a non-Cyclone ROS 2 node parses.
TEST_F(DdsLoopback, ReceivedBytesAreEncapsulatedXcdr1) {
  dds_entity_t writer = 0;
  dds_entity_t reader = 0;
  ASSERT_NO_FATAL_FAILURE(wrench_pair(writer, reader));

  const auto sent = test::sample_wrench_stamped();
  std::vector<uint8_t> bytes;
  ASSERT_TRUE(write_until_received(writer, &sent, [&] {
    ddsi_serdata* serdata = nullptr;
    dds_sample_info_t info;
    const dds_return_t n = dds_takecdr(reader, &serdata, 1, &info, DDS_ANY_STATE);
    if (n != 1) return false;
    const bool ok = info.valid_data;
    if (ok) {
      bytes.resize(ddsi_serdata_size(serdata));
      ddsi_serdata_to_ser(serdata, 0, bytes.size(), bytes.data());
    }
    ddsi_serdata_unref(serdata);
    return ok;
  }));
  std::vector<uint8_t> expected(test::kEncapsulationCdrLe.begin(), test::kEncapsulationCdrLe.end());
  expected.insert(expected.end(), test::kWrenchStampedBody.begin(), test::kWrenchStampedBody.end());
  EXPECT_EQ(bytes, expected);
}

}  // namespace
}  // namespace moth::hil::dds
