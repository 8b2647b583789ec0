#pragma once
// Expedited SDO client (CiA 301 §7.2.4): upload and download of objects of at most 4 bytes, as
// a non-blocking state machine. request -> send the frame it returns -> feed the answers to
// on_frame() -> poll(now) until it is no longer kBusy. Time is passed in; the client never
// reads a clock, blocks or allocates. Used at configure time (sdo_blocking.h drives it over a
// FramePump), but safe anywhere.
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "rt/core/status.h"

namespace moth::drivers::canopen {

enum class SdoState : std::uint8_t {
  kIdle,      // no transfer yet
  kBusy,      // request sent, waiting for the answer
  kDone,      // the server confirmed (download) or answered (upload: value(), size())
  kAborted,   // the server aborted: abort_code(); or the answer broke the protocol
  kTimedOut,  // no answer before the deadline; send abort_frame() to tell the server
};

const char* to_string(SdoState state);

class SdoClient {
 public:
  explicit SdoClient(std::uint8_t node_id);

  // Starts a download (write) of `size_bytes` (1..4) bytes of `value`, little-endian. Returns
  // the request frame to send. A transfer already busy is replaced (its answer is ignored).
  can::CanFrame start_download(std::uint16_t index, std::uint8_t subindex, std::uint32_t value,
                               std::uint8_t size_bytes, std::int64_t now_ns,
                               std::int64_t timeout_ns) noexcept;
  // Starts an upload (read).
  can::CanFrame start_upload(std::uint16_t index, std::uint8_t subindex, std::int64_t now_ns,
                             std::int64_t timeout_ns) noexcept;

  // Takes an answer (COB-ID 0x580 + node). Returns true when the frame was this server's.
  bool on_frame(const can::CanFrame& frame) noexcept;
  // The state at `now_ns` (turns kBusy into kTimedOut after the deadline).
  SdoState poll(std::int64_t now_ns) noexcept;

  [[nodiscard]] SdoState state() const noexcept { return state_; }
  [[nodiscard]] std::uint32_t value() const noexcept { return value_; }  // upload result
  [[nodiscard]] std::uint8_t size() const noexcept { return size_; }     // its bytes (1..4)
  [[nodiscard]] std::uint32_t abort_code() const noexcept { return abort_code_; }
  [[nodiscard]] std::uint16_t index() const noexcept { return index_; }
  [[nodiscard]] std::uint8_t subindex() const noexcept { return subindex_; }
  [[nodiscard]] std::uint8_t node_id() const noexcept { return node_id_; }
  [[nodiscard]] bool is_upload() const noexcept { return upload_; }
  [[nodiscard]] std::int64_t deadline_ns() const noexcept { return deadline_ns_; }
  // The abort request for the current transfer with `code` (e.g. after a timeout: 0x05040000).
  [[nodiscard]] can::CanFrame abort_frame(std::uint32_t code) const noexcept;
  // "node 3: SDO download 0x6060:00 aborted: 0x06020000 (object does not exist ...)".
  void describe(rt::FaultText& out) const noexcept;

 private:
  void fail(std::uint32_t code) noexcept;

  std::uint8_t node_id_;
  SdoState state_ = SdoState::kIdle;
  bool upload_ = false;
  std::uint16_t index_ = 0;
  std::uint8_t subindex_ = 0;
  std::uint32_t value_ = 0;
  std::uint8_t size_ = 0;
  std::uint32_t abort_code_ = 0;
  bool aborted_by_server_ = false;
  std::int64_t deadline_ns_ = 0;
};

}  // namespace moth::drivers::canopen
