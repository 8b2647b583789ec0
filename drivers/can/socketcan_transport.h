#pragma once
// A Transport on a Linux SocketCAN raw socket (PF_CAN, SOCK_RAW, CAN_RAW) bound to one
// interface (can0, vcan1, ...). Opened at configure time (may throw); send() and receive()
// are non-blocking (O_NONBLOCK), batched (sendmmsg/recvmmsg into buffers sized at open) and
// never allocate. Receive timestamps come from SO_TIMESTAMPNS (CLOCK_REALTIME); frames lost to
// a full socket receive buffer are counted from SO_RXQ_OVFL; EAGAIN/ENOBUFS on send are counted
// as dropped frames and returned as kQueueFull.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/can/transport.h"

namespace moth::drivers::can {

// Error classes received by default: bus-off, controller problems (warning, error-passive,
// overflow; CAN_ERR_CRTL) and controller restarted.
std::uint32_t default_error_mask();

struct SocketCanOptions {
  std::string interface;                            // "can0", "vcan1"
  std::vector<CanFilter> filters{CanFilter{}};      // CAN_RAW_FILTER; default accepts all, {} none
  std::uint32_t error_mask = default_error_mask();  // CAN_RAW_ERR_FILTER
  bool fd_frames = false;                           // CAN_RAW_FD_FRAMES
  bool receive_own_messages = false;                // CAN_RAW_RECV_OWN_MSGS
  int send_buffer_bytes = 0;                        // SO_SNDBUF; 0: the kernel's default
  int receive_buffer_bytes = 0;                     // SO_RCVBUF; 0: the kernel's default
  std::size_t batch_frames = 32;                    // frames per sendmmsg/recvmmsg call
};

// Opening failed; what() names the interface and the cause.
class CanOpenError : public std::runtime_error {
 public:
  CanOpenError(const std::string& what, int error_number)
      : std::runtime_error(what), errno_(error_number) {}
  [[nodiscard]] int error_number() const { return errno_; }

 private:
  int errno_;
};

class SocketCanTransport final : public Transport {
 public:
  // Throws CanOpenError: "this kernel has no SocketCAN (PF_CAN) support; run the vcan tests
  // inside tools/vcan-run", "no CAN interface 'can7'", or the failing call and its errno text.
  explicit SocketCanTransport(const SocketCanOptions& options);
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  IoResult send(std::span<const CanFrame> frames) noexcept override;
  IoResult receive(std::span<CanFrame> out) noexcept override;
  [[nodiscard]] const TransportCounters& counters() const noexcept override { return counters_; }
  [[nodiscard]] int last_errno() const noexcept override { return last_errno_; }

  [[nodiscard]] int interface_index() const { return interface_index_; }
  [[nodiscard]] int fd() const { return fd_; }

 private:
  struct Buffers;  // kernel frame structs, iovecs, mmsghdrs and cmsg space, sized at open

  int fd_ = -1;
  int interface_index_ = 0;
  bool fd_frames_ = false;
  int last_errno_ = 0;
  std::uint32_t last_overflow_ = 0;  // SO_RXQ_OVFL is a running total of the socket's drops
  TransportCounters counters_;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace moth::drivers::can
