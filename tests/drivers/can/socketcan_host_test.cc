// On a host whose kernel has no PF_CAN (a CI machine), opening fails with a message that says
// what to do. Where the kernel has SocketCAN (a lab PC) the premise does not hold: skipped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include "drivers/can/socketcan_transport.h"

namespace moth::drivers::can {
namespace {

TEST(SocketCanHost, NoPfCanGivesAClearError) {
  const int probe = ::socket(PF_CAN, SOCK_RAW, 1 /* CAN_RAW */);
  if (probe >= 0) {
    ::close(probe);
    GTEST_SKIP() << "this kernel has SocketCAN; the vcan tests cover it";
  }
  SocketCanOptions options;
  options.interface = "vcan0";
  try {
    SocketCanTransport transport(options);
    FAIL() << "opened a CAN socket on a kernel without PF_CAN";
  } catch (const CanOpenError& error) {
    EXPECT_THAT(error.what(), testing::HasSubstr("this kernel has no SocketCAN (PF_CAN) support; "
                                                 "run the vcan tests inside tools/vcan-run"));
  }
}

}  // namespace
}  // namespace moth::drivers::can
