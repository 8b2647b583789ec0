#pragma once
// A CAN transport: a non-blocking, batched send and receive of CanFrames and the health
// counters a driver reads. SocketCanTransport (a raw socket on can0, vcan1, ...) and the
// endpoints of InProcessBus implement it, so the same driver code runs on the real rig, on
// vcan and in-process. send() and receive() are cycle-path calls: they never block, allocate,
// lock or log, and report through status codes.
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/can/can_frame.h"

namespace moth::drivers::can {

enum class [[nodiscard]] CanStatus : std::uint8_t{
    kOk = 0,
    kQueueFull,     // send: the transmit queue is full (EAGAIN, ENOBUFS); the rest were dropped
    kInvalidFrame,  // send: a frame fails is_valid(), or is FD on a transport without FD
    kIoError,       // any other failure of the OS; last_errno() says which
};

// What send() and receive() did: how many frames were queued or read, and why they stopped.
struct [[nodiscard]] IoResult {
  std::size_t count = 0;
  CanStatus status = CanStatus::kOk;
};

// The controller's error state as error frames report it (error-active is the healthy state).
enum class BusState : std::uint8_t { kErrorActive, kErrorWarning, kErrorPassive, kBusOff };

// Monotonic counters since the transport was opened. Every frame given to send() is either
// sent or dropped: frames_sent + send_dropped == frames attempted, never a silent loss.
struct TransportCounters {
  std::uint64_t frames_sent = 0;
  std::uint64_t send_dropped = 0;     // refused (queue full, invalid frame, I/O error)
  std::uint64_t send_queue_full = 0;  // calls that met EAGAIN/ENOBUFS (or a full queue)
  std::uint64_t frames_received = 0;  // every frame receive() returned, error frames included
  std::uint64_t receive_dropped = 0;  // lost because the receive queue was full
  std::uint64_t io_errors = 0;        // calls that failed for another reason
  // Decoded error frames (see decode_error_frame).
  std::uint64_t error_frames = 0;
  std::uint64_t bus_off_events = 0;
  std::uint64_t error_passive_events = 0;
  std::uint64_t error_warning_events = 0;
  std::uint64_t controller_overflows = 0;  // the controller lost frames (CAN_ERR_CRTL_*_OVERFLOW)
  std::uint64_t restarts = 0;              // the controller came back from bus-off
  BusState bus_state = BusState::kErrorActive;
};

// Folds one error frame (SocketCAN layout: class bits in id, controller details in data[1])
// into the counters and the bus state. Bus-off wins until a restart is reported.
void decode_error_frame(const CanFrame& frame, TransportCounters& counters) noexcept;
// The error frame a controller reports on entering bus-off (CAN_ERR_BUSOFF, SocketCAN layout),
// for fault injection: vcan carries an error frame sent from user space to every socket whose
// CAN_RAW_ERR_FILTER has the class, and InProcessBus to endpoints whose error_mask has it.
[[nodiscard]] CanFrame make_bus_off_error_frame() noexcept;

class Transport {
 public:
  virtual ~Transport() = default;

  // Queues frames in order without blocking. Stops at the first frame that cannot be queued;
  // that frame and the rest count as dropped (a caller that retries them later makes new
  // attempts).
  virtual IoResult send(std::span<const CanFrame> frames) noexcept = 0;
  // Reads up to out.size() waiting frames without blocking; 0 frames is kOk.
  virtual IoResult receive(std::span<CanFrame> out) noexcept = 0;

  [[nodiscard]] virtual const TransportCounters& counters() const noexcept = 0;
  // errno of the last kIoError or kQueueFull (0 when none, and on InProcessBus).
  [[nodiscard]] virtual int last_errno() const noexcept = 0;
};

}  // namespace moth::drivers::can
