#include <gtest/gtest.h>

#include <array>
#include <string>

#include "drivers/can/in_process_bus.h"
#include "drivers/canopen/object_dictionary.h"
#include "drivers/canopen/sdo_abort.h"
#include "drivers/canopen/sdo_blocking.h"
#include "drivers/canopen/sdo_client.h"
#include "drivers/canopen/sdo_server.h"
#include "tests/drivers/canopen/canopen_test_rig.h"

namespace moth::drivers::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class Sdo : public ::testing::Test {
 protected:
  Sdo() : bus_(test::rig_endpoints(0)), server_(5, dictionary_) {
    dictionary_.add({0x1000, 0, 4, OdAccess::kConst, false, false, 0x00020192, "device type"});
    dictionary_.add({0x6060, 0, 1, OdAccess::kReadWrite, true, true, 0, "modes of operation"});
    dictionary_.add({0x1017, 0, 2, OdAccess::kReadWrite, false, false, 100, "heartbeat"});
    dictionary_.add({0x2001, 0, 4, OdAccess::kWriteOnly, false, false, 0, "write only"});
  }

  // The server answers whatever the client endpoint sent.
  void serve() {
    for (const can::CanFrame& request : test::drain_all(bus_.endpoint(1))) {
      if (const auto answer = server_.on_frame(request)) {
        ASSERT_EQ(bus_.endpoint(1).send(std::array{*answer}).count, 1u);
      }
    }
  }
  void deliver(SdoClient& client) {
    for (const can::CanFrame& answer : test::drain_all(bus_.endpoint(0))) client.on_frame(answer);
  }

  can::InProcessBus bus_;
  ObjectDictionary dictionary_;
  SdoServer server_;
};

TEST_F(Sdo, ExpeditedDownloadBytesAndConfirmation) {
  SdoClient client(5);
  const can::CanFrame request = client.start_download(0x6060, 0, 8, 1, 0, 100 * kMs);
  EXPECT_EQ(request.id, 0x605u);
  ASSERT_EQ(request.len, 8);
  // 0x2F: ccs 1, n = 3 unused bytes, expedited, size indicated.
  const std::array<std::uint8_t, 8> expected{0x2F, 0x60, 0x60, 0x00, 0x08, 0, 0, 0};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(request.data[i], expected[i]) << i;
  ASSERT_EQ(bus_.endpoint(0).send(std::array{request}).count, 1u);
  serve();
  const auto answers = test::drain_all(bus_.endpoint(0));
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_EQ(answers[0].id, 0x585u);
  EXPECT_EQ(answers[0].data[0], 0x60);
  EXPECT_EQ(answers[0].data[1], 0x60);
  EXPECT_EQ(answers[0].data[2], 0x60);
  EXPECT_TRUE(client.on_frame(answers[0]));
  EXPECT_EQ(client.poll(1 * kMs), SdoState::kDone);
  EXPECT_EQ(dictionary_.find(0x6060, 0)->value, 8u);
  // Two- and four-byte commands.
  EXPECT_EQ(client.start_download(0x1017, 0, 250, 2, 0, kMs).data[0], 0x2B);
  EXPECT_EQ(client.start_download(0x1017, 0, 250, 4, 0, kMs).data[0], 0x23);
}

TEST_F(Sdo, ExpeditedUploadReturnsValueAndSize) {
  SdoClient client(5);
  ASSERT_EQ(bus_.endpoint(0).send(std::array{client.start_upload(0x1000, 0, 0, kMs)}).count, 1u);
  serve();
  const auto answers = test::drain_all(bus_.endpoint(0));
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_EQ(answers[0].data[0], 0x43);  // scs 2, 4 bytes, expedited, size indicated
  client.on_frame(answers[0]);
  EXPECT_EQ(client.poll(0), SdoState::kDone);
  EXPECT_EQ(client.value(), 0x00020192u);
  EXPECT_EQ(client.size(), 4);
}

TEST_F(Sdo, AbortCodesComeBackInWords) {
  struct Case {
    bool upload;
    std::uint16_t index;
    std::uint8_t sub;
    std::uint8_t size;
    std::uint32_t code;
    const char* words;
  };
  const Case cases[] = {
      {false, 0x6099, 0, 1, 0x06020000, "object does not exist in the object dictionary"},
      {false, 0x6060, 3, 1, 0x06090011, "sub-index does not exist"},
      {false, 0x1000, 0, 4, 0x06010002, "attempt to write a read only object"},
      {true, 0x2001, 0, 0, 0x06010001, "attempt to read a write only object"},
      {false, 0x1017, 0, 4, 0x06070012,
       "data type does not match, length of service parameter too high"},
  };
  for (const Case& c : cases) {
    SdoClient client(5);
    const can::CanFrame request = c.upload
                                      ? client.start_upload(c.index, c.sub, 0, kMs)
                                      : client.start_download(c.index, c.sub, 1, c.size, 0, kMs);
    ASSERT_EQ(bus_.endpoint(0).send(std::array{request}).count, 1u);
    serve();
    deliver(client);
    EXPECT_EQ(client.poll(0), SdoState::kAborted) << std::hex << c.code;
    EXPECT_EQ(client.abort_code(), c.code);
    EXPECT_STREQ(describe_sdo_abort(client.abort_code()), c.words);
  }
  EXPECT_EQ(dictionary_.find(0x1000, 0)->value, 0x00020192u);  // unchanged by the refused write
  rt::FaultText text;
  SdoClient client(5);
  (void)bus_.endpoint(0).send(std::array{client.start_download(0x6099, 0, 8, 1, 0, kMs)});
  serve();
  deliver(client);
  (void)client.poll(0);
  client.describe(text);
  EXPECT_STREQ(text.text,
               "node 5: SDO download 0x6099:00 aborted by the device: 0x06020000 (object does not "
               "exist in the object dictionary)");
}

TEST_F(Sdo, TimeoutAtTheDeadlineNotBefore) {
  SdoClient client(5);
  (void)client.start_download(0x6060, 0, 8, 1, 10 * kMs, 100 * kMs);
  EXPECT_EQ(client.poll(10 * kMs + 100 * kMs - 1), SdoState::kBusy);
  EXPECT_EQ(client.poll(10 * kMs + 100 * kMs), SdoState::kTimedOut);
  EXPECT_EQ(client.abort_code(), sdo_abort::kTimeout);
  const can::CanFrame abort = client.abort_frame(sdo_abort::kTimeout);
  EXPECT_EQ(abort.data[0], 0x80);
  EXPECT_EQ(abort.data[4], 0x00);
  EXPECT_EQ(abort.data[5], 0x00);
  EXPECT_EQ(abort.data[6], 0x04);
  EXPECT_EQ(abort.data[7], 0x05);
  // A late answer after the timeout changes nothing.
  can::CanFrame late;
  late.id = 0x585;
  late.len = 8;
  late.data[0] = 0x60;
  EXPECT_TRUE(client.on_frame(late));
  EXPECT_EQ(client.state(), SdoState::kTimedOut);
}

TEST(SdoBlocking, DrivesTheClientOverTheFramePumpAndThrowsWithTheAbortInWords) {
  test::InProcessRig rig({7});
  rig.power_on();
  (void)test::drain_all(rig.master());  // the boot-up
  SdoClient client(7);
  int other_frames = 0;
  SdoLink link{rig.master(), rig, [&](const can::CanFrame&) { ++other_frames; }, 50 * kMs};
  sdo_download(link, client, 0x6060, 0, 8, 1);
  EXPECT_EQ(rig.node(0).dictionary().find(0x6060, 0)->value, 8u);
  EXPECT_EQ(sdo_upload(link, client, 0x6061, 0), 8u);  // the display follows the mode
  try {
    sdo_download(link, client, 0x6060, 0, 3, 1);  // profile position: not supported
    FAIL();
  } catch (const SdoError& error) {
    EXPECT_EQ(error.abort_code(), 0x06090030u);
    EXPECT_STREQ(error.what(),
                 "node 7: SDO download 0x6060:00 aborted by the device: 0x06090030 (invalid value "
                 "for parameter (download only))");
  }
  // A node that does not answer: the helper gives up at the timeout, no sooner.
  rig.mute(0, true);
  const std::int64_t start = rig.now_ns();
  try {
    (void)sdo_upload(link, client, 0x1000, 0);
    FAIL();
  } catch (const SdoError& error) {
    EXPECT_EQ(error.abort_code(), sdo_abort::kTimeout);
    EXPECT_EQ(rig.now_ns() - start, 50 * kMs);
    EXPECT_STREQ(error.what(), "node 7: SDO upload 0x1000:00: no answer (timed out)");
  }
}

}  // namespace
}  // namespace moth::drivers::canopen
