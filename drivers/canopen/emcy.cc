#include "drivers/canopen/emcy.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"

namespace moth::drivers::canopen {

const char* describe_emcy_code(std::uint16_t code) {
  switch (code) {  // the specific codes first, then the classes by their high bits
    case 0x0000:
      return "error reset / no error";
    case 0x8110:
      return "CAN overrun (objects lost)";
    case 0x8120:
      return "CAN in error passive mode";
    case 0x8130:
      return "life guard or heartbeat error";
    case 0x8140:
      return "recovered from bus off";
    case 0x8150:
      return "CAN-ID collision";
    case 0x8210:
      return "PDO not processed due to length error";
    case 0x8220:
      return "PDO length exceeded";
    case 0x8611:
      return "following error";
    case 0x7300:
      return "sensor";
    case 0x7305:
      return "incremental sensor 1 fault";
    case 0x5530:
      return "data storage (EEPROM)";
    default:
      break;
  }
  switch (code >> 8) {
    case 0x10:
      return "generic error";
    case 0x20:
      return "current";
    case 0x21:
      return "current, device input side";
    case 0x22:
      return "current inside the device";
    case 0x23:
      return "current, device output side";
    case 0x30:
      return "voltage";
    case 0x31:
      return "mains voltage";
    case 0x32:
      return "voltage inside the device";
    case 0x33:
      return "output voltage";
    case 0x40:
      return "temperature";
    case 0x41:
      return "ambient temperature";
    case 0x42:
      return "device temperature";
    case 0x50:
      return "device hardware";
    case 0x60:
      return "device software";
    case 0x61:
      return "internal software";
    case 0x62:
      return "user software";
    case 0x63:
      return "data set";
    case 0x70:
      return "additional modules";
    case 0x71:
      return "motor";
    case 0x73:
      return "sensor";
    case 0x80:
      return "monitoring";
    case 0x81:
      return "communication";
    case 0x82:
      return "protocol error";
    case 0x84:
      return "velocity speed controller";
    case 0x85:
      return "position controller";
    case 0x86:
      return "positioning controller";
    case 0x90:
      return "external error";
    case 0xF0:
      return "additional functions";
    case 0xFF:
      return "device specific";
    default:
      return "unknown error code";
  }
}

void describe_error_register(std::uint8_t error_register, char* out, std::size_t size) {
  static constexpr const char* kBits[8] = {"generic",     "current",       "voltage",
                                           "temperature", "communication", "device profile",
                                           "reserved",    "manufacturer"};
  if (size == 0) return;
  out[0] = '\0';
  std::size_t used = 0;
  for (int bit = 0; bit < 8; ++bit) {
    if ((error_register & (1u << bit)) == 0) continue;
    const int n = std::snprintf(out + used, size - used, "%s%s", used == 0 ? "" : ", ", kBits[bit]);
    if (n < 0 || static_cast<std::size_t>(n) >= size - used) return;
    used += static_cast<std::size_t>(n);
  }
  if (used == 0) std::snprintf(out, size, "none");
}

can::CanFrame make_emcy_frame(std::uint8_t node_id, const EmcyMessage& message) {
  can::CanFrame frame = make_frame(kEmcyBase + node_id, 8);
  put_u16(&frame.data[0], message.error_code);
  frame.data[2] = message.error_register;
  for (std::size_t i = 0; i < 5; ++i) frame.data[3 + i] = message.vendor[i];
  return frame;
}

EmcyConsumer::EmcyConsumer(std::uint8_t node_id) : node_id_(node_id) {
  if (!is_valid_node_id(node_id)) {
    throw std::invalid_argument("EMCY consumer: node id " + std::to_string(node_id) +
                                " outside 1..127");
  }
}

bool EmcyConsumer::on_frame(const can::CanFrame& frame) noexcept {
  if (frame.id != kEmcyBase + node_id_ || frame.extended || frame.remote) return false;
  if (frame.len < 3) {
    // A truncated EMCY still says the device has a problem: fault, with what arrived.
    last_.set("EMCY from node %u: malformed (%u data bytes, expected 8)", node_id_, frame.len);
    if (!faulted_) {
      faulted_ = true;
      reason_ = last_;
    }
    return true;
  }
  ++count_;
  message_.error_code = get_u16(&frame.data[0]);
  message_.error_register = frame.data[2];
  for (std::size_t i = 0; i < 5; ++i)
    message_.vendor[i] = i + 3 < frame.len ? frame.data[3 + i] : 0;
  char bits[96];
  describe_error_register(message_.error_register, bits, sizeof(bits));
  last_.set("EMCY from node %u: 0x%04X (%s), register 0x%02X (%s)", node_id_, message_.error_code,
            describe_emcy_code(message_.error_code), message_.error_register, bits);
  if (message_.error_code != 0 && !faulted_) {
    faulted_ = true;
    reason_ = last_;
  }
  return true;
}

}  // namespace moth::drivers::canopen
