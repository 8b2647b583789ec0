#pragma once
// A CAN bus inside one process: N endpoints, each a Transport with the semantics of a
// SocketCAN raw socket on one interface, for the set-up where emulated devices and the drivers
// run in the same process.
//
//  - A frame sent by one endpoint is delivered to every other endpoint whose filters accept it
//    (any one of its CanFilters matches; the default accepts all, an empty list none). Error
//    frames bypass the filters and go to endpoints whose error_mask has one of their class bits.
//  - No self-receive, unless the endpoint sets receive_own_messages (CAN_RAW_RECV_OWN_MSGS).
//  - FD frames reach only endpoints with fd_frames (CAN_RAW_FD_FRAMES); an endpoint without it
//    cannot send them (kInvalidFrame).
//  - Each endpoint's receive queue holds queue_capacity frames; a frame arriving at a full queue
//    is dropped and counted in that endpoint's receive_dropped (like a full socket buffer). The
//    sender is not told, as on a real bus.
//  - Receive timestamps are the time last given to set_time_ns(): the bus never reads a clock.
//
// Single-threaded: all endpoints are used from one thread (the in-process set-up runs devices
// and drivers on the RT thread). No locks; nothing allocates after construction.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "drivers/can/transport.h"

namespace moth::drivers::can {

struct EndpointConfig {
  std::vector<CanFilter> filters{CanFilter{}};  // default: accept every data/remote frame
  std::uint32_t error_mask = 0;                 // CAN_ERR_* classes to receive; 0: none
  bool receive_own_messages = false;
  bool fd_frames = false;
  std::size_t queue_capacity = 64;  // frames; at least 1
};

class InProcessBus {
 public:
  // Throws std::invalid_argument on an endpoint with queue_capacity 0.
  explicit InProcessBus(const std::vector<EndpointConfig>& endpoints,
                        std::int32_t interface_index = 1);
  ~InProcessBus();
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  [[nodiscard]] std::size_t endpoint_count() const { return endpoints_.size(); }
  // The i-th endpoint; valid as long as the bus.
  [[nodiscard]] Transport& endpoint(std::size_t i);

  // The time stamped on frames sent from now on (ns, same clock as CanFrame::receive_time_ns).
  void set_time_ns(std::int64_t now_ns) noexcept { now_ns_ = now_ns; }

 private:
  class Endpoint;
  void deliver(const Endpoint& sender, const CanFrame& frame) noexcept;

  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::int32_t interface_index_;
  std::int64_t now_ns_ = 0;
};

}  // namespace moth::drivers::can
