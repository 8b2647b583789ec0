#pragma once
// Configure-time SDO: drives an SdoClient over a FramePump until the transfer ends. Frames
// that are not the SDO answer (heartbeats, boot-ups, EMCYs arriving meanwhile) go to `other`
// (when set) so nothing received is lost. Throws SdoError with the node, the object, and the
// abort code in words. Blocks and may allocate: configure time only.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/can/transport.h"
#include "drivers/canopen/frame_pump.h"
#include "drivers/canopen/sdo_client.h"

namespace moth::drivers::canopen {

class SdoError : public std::runtime_error {
 public:
  SdoError(const std::string& what, std::uint32_t abort_code)
      : std::runtime_error(what), abort_code_(abort_code) {}
  [[nodiscard]] std::uint32_t abort_code() const { return abort_code_; }

 private:
  std::uint32_t abort_code_;
};

using FrameSink = std::function<void(const can::CanFrame&)>;

struct SdoLink {
  can::Transport& transport;
  FramePump& pump;
  FrameSink other;                        // frames that are not the answer; may be empty
  std::int64_t timeout_ns = 100'000'000;  // per transfer
};

void sdo_download(SdoLink& link, SdoClient& client, std::uint16_t index, std::uint8_t subindex,
                  std::uint32_t value, std::uint8_t size_bytes);
std::uint32_t sdo_upload(SdoLink& link, SdoClient& client, std::uint16_t index,
                         std::uint8_t subindex);

// One SDO write of a configuration list (what moth sets on a drive).
struct SdoWrite {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint32_t value = 0;
  std::uint8_t size_bytes = 4;
  const char* what = "";  // what the write is for, for the error text
};

// Sends every write in order; the first failure throws (the text names the write's purpose).
void sdo_download_all(SdoLink& link, SdoClient& client, const std::vector<SdoWrite>& writes);

// Sends frames (configure time): throws std::runtime_error when the transport refuses one.
void send_or_throw(can::Transport& transport, const can::CanFrame& frame, const char* what);

// Receives everything waiting and hands each frame to `sink`.
void drain(can::Transport& transport, const FrameSink& sink);

}  // namespace moth::drivers::canopen
