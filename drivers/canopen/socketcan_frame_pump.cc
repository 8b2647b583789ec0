#include <poll.h>  // ppoll (_GNU_SOURCE, set by g++)
#include <time.h>

#include <cerrno>
#include <stdexcept>

#include "drivers/can/socketcan_transport.h"
#include "drivers/canopen/frame_pump.h"

namespace moth::drivers::canopen {

std::int64_t SocketCanFramePump::now_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

void SocketCanFramePump::wait_for_frames(can::Transport& transport, std::int64_t deadline_ns) {
  auto* socket = dynamic_cast<can::SocketCanTransport*>(&transport);
  if (socket == nullptr) {
    throw std::invalid_argument(
        "SocketCanFramePump: the transport is not a SocketCanTransport (an in-process bus needs "
        "the in-process rig's frame pump)");
  }
  const std::int64_t remaining_ns = deadline_ns - now_ns();
  if (remaining_ns <= 0) return;
  pollfd descriptor{socket->fd(), POLLIN, 0};
  // ppoll: a ns timeout, so that the wait ends at the deadline, not at the next whole ms.
  const timespec timeout{static_cast<time_t>(remaining_ns / 1'000'000'000),
                         static_cast<long>(remaining_ns % 1'000'000'000)};
  const int result = ppoll(&descriptor, 1, &timeout, nullptr);
  if (result < 0 && errno != EINTR) {
    throw std::runtime_error("SocketCanFramePump: poll() failed");
  }
}

}  // namespace moth::drivers::canopen
