#include "drivers/canopen/sdo_server.h"

#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"
#include "drivers/canopen/sdo_abort.h"

namespace moth::drivers::canopen {

SdoServer::SdoServer(std::uint8_t node_id, ObjectDictionary& dictionary)
    : node_id_(node_id), dictionary_(dictionary) {
  if (!is_valid_node_id(node_id)) {
    throw std::invalid_argument("SDO server: node id " + std::to_string(node_id) +
                                " outside 1..127");
  }
}

can::CanFrame SdoServer::abort(std::uint16_t index, std::uint8_t subindex,
                               std::uint32_t code) noexcept {
  ++aborts_sent_;
  last_abort_code_ = code;
  can::CanFrame frame = make_frame(kSdoTxBase + node_id_, 8);
  frame.data[0] = 0x80;
  put_u16(&frame.data[1], index);
  frame.data[3] = subindex;
  put_u32(&frame.data[4], code);
  return frame;
}

std::optional<can::CanFrame> SdoServer::on_frame(const can::CanFrame& frame) noexcept {
  if (frame.id != kSdoRxBase + node_id_ || frame.extended || frame.remote) return std::nullopt;
  if (frame.len != 8) return abort(0, 0, sdo_abort::kCommandSpecifier);
  const std::uint8_t command = frame.data[0];
  const std::uint16_t index = get_u16(&frame.data[1]);
  const std::uint8_t subindex = frame.data[3];
  const std::uint8_t ccs = command >> 5;
  can::CanFrame answer = make_frame(kSdoTxBase + node_id_, 8);
  put_u16(&answer.data[1], index);
  answer.data[3] = subindex;
  switch (ccs) {
    case 1: {  // initiate download
      if ((command & 0x02) == 0) return abort(index, subindex, sdo_abort::kCommandSpecifier);
      const std::uint8_t size =
          (command & 0x01) != 0 ? static_cast<std::uint8_t>(4 - ((command >> 2) & 0x03)) : 0;
      const std::uint32_t value = get_u32(&frame.data[4]);
      const std::uint32_t code = dictionary_.sdo_write(index, subindex, value, size);
      if (code != 0) return abort(index, subindex, code);
      answer.data[0] = 0x60;
      return answer;
    }
    case 2: {  // initiate upload
      std::uint32_t value = 0;
      std::uint8_t size = 0;
      const std::uint32_t code = dictionary_.sdo_read(index, subindex, value, size);
      if (code != 0) return abort(index, subindex, code);
      answer.data[0] = static_cast<std::uint8_t>(0x40 | ((4 - size) << 2) | 0x03);
      for (std::uint8_t i = 0; i < size; ++i) {
        answer.data[4 + i] = static_cast<std::uint8_t>(value >> (8 * i));
      }
      return answer;
    }
    case 4:  // the client aborts: nothing to answer
      return std::nullopt;
    default:
      return abort(index, subindex, sdo_abort::kCommandSpecifier);
  }
}

}  // namespace moth::drivers::canopen
