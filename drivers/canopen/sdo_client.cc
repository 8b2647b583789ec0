#include "drivers/canopen/sdo_client.h"

#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"
#include "drivers/canopen/sdo_abort.h"

namespace moth::drivers::canopen {

const char* to_string(SdoState state) {
  switch (state) {
    case SdoState::kIdle:
      return "idle";
    case SdoState::kBusy:
      return "busy";
    case SdoState::kDone:
      return "done";
    case SdoState::kAborted:
      return "aborted";
    case SdoState::kTimedOut:
      return "timed out";
  }
  return "unknown";
}

SdoClient::SdoClient(std::uint8_t node_id) : node_id_(node_id) {
  if (!is_valid_node_id(node_id)) {
    throw std::invalid_argument("SDO client: node id " + std::to_string(node_id) +
                                " outside 1..127");
  }
}

namespace {
can::CanFrame request(std::uint8_t node_id, std::uint8_t command, std::uint16_t index,
                      std::uint8_t subindex) {
  can::CanFrame frame = make_frame(kSdoRxBase + node_id, 8);
  frame.data[0] = command;
  put_u16(&frame.data[1], index);
  frame.data[3] = subindex;
  return frame;
}
}  // namespace

can::CanFrame SdoClient::start_download(std::uint16_t index, std::uint8_t subindex,
                                        std::uint32_t value, std::uint8_t size_bytes,
                                        std::int64_t now_ns, std::int64_t timeout_ns) noexcept {
  if (size_bytes < 1) size_bytes = 1;
  if (size_bytes > 4) size_bytes = 4;
  upload_ = false;
  index_ = index;
  subindex_ = subindex;
  value_ = value;
  size_ = size_bytes;
  abort_code_ = 0;
  aborted_by_server_ = false;
  deadline_ns_ = now_ns + timeout_ns;
  state_ = SdoState::kBusy;
  // ccs = 1 (initiate download), n = 4 - size, e = 1 (expedited), s = 1 (size indicated).
  const auto command = static_cast<std::uint8_t>(0x20 | ((4 - size_bytes) << 2) | 0x03);
  can::CanFrame frame = request(node_id_, command, index, subindex);
  for (std::uint8_t i = 0; i < size_bytes; ++i) {
    frame.data[4 + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
  return frame;
}

can::CanFrame SdoClient::start_upload(std::uint16_t index, std::uint8_t subindex,
                                      std::int64_t now_ns, std::int64_t timeout_ns) noexcept {
  upload_ = true;
  index_ = index;
  subindex_ = subindex;
  value_ = 0;
  size_ = 0;
  abort_code_ = 0;
  aborted_by_server_ = false;
  deadline_ns_ = now_ns + timeout_ns;
  state_ = SdoState::kBusy;
  return request(node_id_, 0x40, index, subindex);  // ccs = 2 (initiate upload)
}

void SdoClient::fail(std::uint32_t code) noexcept {
  abort_code_ = code;
  state_ = SdoState::kAborted;
}

bool SdoClient::on_frame(const can::CanFrame& frame) noexcept {
  if (frame.id != kSdoTxBase + node_id_ || frame.extended || frame.remote) return false;
  if (state_ != SdoState::kBusy) return true;  // a late or stray answer: ours, but ignored
  if (frame.len != 8) {
    fail(sdo_abort::kCommandSpecifier);
    return true;
  }
  const std::uint8_t command = frame.data[0];
  const std::uint16_t index = get_u16(&frame.data[1]);
  const std::uint8_t subindex = frame.data[3];
  const std::uint8_t scs = command >> 5;
  if (scs == 4) {                                               // abort transfer
    if (index != index_ || subindex != subindex_) return true;  // not about this transfer
    aborted_by_server_ = true;
    fail(get_u32(&frame.data[4]));
    return true;
  }
  if (index != index_ || subindex != subindex_) {
    fail(sdo_abort::kCommandSpecifier);
    return true;
  }
  if (!upload_) {
    if (scs == 3) {
      state_ = SdoState::kDone;
    } else {
      fail(sdo_abort::kCommandSpecifier);
    }
    return true;
  }
  // Upload: scs = 2, and only the expedited form (e = 1) is supported.
  if (scs != 2 || (command & 0x02) == 0) {
    fail(sdo_abort::kCommandSpecifier);
    return true;
  }
  size_ = (command & 0x01) != 0 ? static_cast<std::uint8_t>(4 - ((command >> 2) & 0x03)) : 4;
  value_ = 0;
  for (std::uint8_t i = 0; i < size_; ++i) {
    value_ |= static_cast<std::uint32_t>(frame.data[4 + i]) << (8 * i);
  }
  state_ = SdoState::kDone;
  return true;
}

SdoState SdoClient::poll(std::int64_t now_ns) noexcept {
  if (state_ == SdoState::kBusy && now_ns >= deadline_ns_) {
    state_ = SdoState::kTimedOut;
    abort_code_ = sdo_abort::kTimeout;
  }
  return state_;
}

can::CanFrame SdoClient::abort_frame(std::uint32_t code) const noexcept {
  can::CanFrame frame = request(node_id_, 0x80, index_, subindex_);
  put_u32(&frame.data[4], code);
  return frame;
}

void SdoClient::describe(rt::FaultText& out) const noexcept {
  const char* kind = upload_ ? "upload" : "download";
  switch (state_) {
    case SdoState::kAborted:
      out.set("node %u: SDO %s 0x%04X:%02X %s: 0x%08X (%s)", node_id_, kind, index_, subindex_,
              aborted_by_server_ ? "aborted by the device" : "failed (protocol)", abort_code_,
              describe_sdo_abort(abort_code_));
      return;
    case SdoState::kTimedOut:
      out.set("node %u: SDO %s 0x%04X:%02X: no answer (timed out)", node_id_, kind, index_,
              subindex_);
      return;
    default:
      out.set("node %u: SDO %s 0x%04X:%02X %s", node_id_, kind, index_, subindex_,
              to_string(state_));
  }
}

}  // namespace moth::drivers::canopen
