#pragma once
// Expedited SDO server (device side): answers the requests on 0x600 + node from an
// ObjectDictionary, with the dictionary's access rights and abort codes. Segmented and block
// transfers are answered with abort 0x05040001 (the dictionary holds objects of <= 4 bytes).
#include <cstdint>
#include <optional>

#include "drivers/can/can_frame.h"
#include "drivers/canopen/object_dictionary.h"

namespace moth::drivers::canopen {

class SdoServer {
 public:
  SdoServer(std::uint8_t node_id, ObjectDictionary& dictionary);

  // The answer to a request addressed to this server; nullopt for any other frame (and for a
  // client's abort, which has no answer).
  std::optional<can::CanFrame> on_frame(const can::CanFrame& frame) noexcept;

  [[nodiscard]] std::uint64_t aborts_sent() const noexcept { return aborts_sent_; }
  [[nodiscard]] std::uint32_t last_abort_code() const noexcept { return last_abort_code_; }

 private:
  can::CanFrame abort(std::uint16_t index, std::uint8_t subindex, std::uint32_t code) noexcept;

  std::uint8_t node_id_;
  ObjectDictionary& dictionary_;
  std::uint64_t aborts_sent_ = 0;
  std::uint32_t last_abort_code_ = 0;
};

}  // namespace moth::drivers::canopen
