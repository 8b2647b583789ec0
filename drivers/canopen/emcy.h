#pragma once
// EMCY (CiA 301 §7.2.7): the producer (device) sends 0x080 + node with the error code (u16),
// the error register (0x1001, u8) and 5 manufacturer bytes. The consumer (master) turns an
// EMCY into a fault with the code in words: "EMCY from node 3: 0x2310 (current, device output
// side), register 0x03 (generic, current)". Code 0x0000 is "error reset / no error": reported,
// not a fault.
#include <array>
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "rt/core/status.h"

namespace moth::drivers::canopen {

// The error code's class in words (CiA 301 table 21 and the CiA 402 codes a drive sends).
const char* describe_emcy_code(std::uint16_t code);
// Writes the error register's set bits ("generic, current, ...") into fixed storage.
void describe_error_register(std::uint8_t error_register, char* out, std::size_t size);

namespace error_register {
inline constexpr std::uint8_t kGeneric = 0x01;
inline constexpr std::uint8_t kCurrent = 0x02;
inline constexpr std::uint8_t kVoltage = 0x04;
inline constexpr std::uint8_t kTemperature = 0x08;
inline constexpr std::uint8_t kCommunication = 0x10;
inline constexpr std::uint8_t kDeviceProfile = 0x20;
inline constexpr std::uint8_t kManufacturer = 0x80;
}  // namespace error_register

struct EmcyMessage {
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> vendor{};
};

can::CanFrame make_emcy_frame(std::uint8_t node_id, const EmcyMessage& message);

class EmcyConsumer {
 public:
  explicit EmcyConsumer(std::uint8_t node_id);

  // Takes a frame; true when it was this node's EMCY. A non-zero code latches the fault.
  bool on_frame(const can::CanFrame& frame) noexcept;
  [[nodiscard]] rt::Status status() const noexcept {
    return faulted_ ? rt::Status::kFault : rt::Status::kOk;
  }
  [[nodiscard]] const rt::FaultText& fault_reason() const noexcept { return reason_; }
  // The last EMCY (an error reset included) in words.
  [[nodiscard]] const rt::FaultText& last_message() const noexcept { return last_; }
  [[nodiscard]] const EmcyMessage& last() const noexcept { return message_; }
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  void clear_fault() noexcept { faulted_ = false; }

 private:
  std::uint8_t node_id_;
  bool faulted_ = false;
  EmcyMessage message_;
  std::uint64_t count_ = 0;
  rt::FaultText reason_;
  rt::FaultText last_;
};

}  // namespace moth::drivers::canopen
