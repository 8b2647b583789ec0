#pragma once
// The SDO writes that put a PDO mapping into a device (CiA 301 §7.5.2.35-38): disable the PDO
// (COB-ID bit 31), clear the mapping count, write the mapping words, set the count, set the
// transmission type, enable the PDO with its COB-ID. RPDO n: 0x1400+n-1 / 0x1600+n-1;
// TPDO n: 0x1800+n-1 / 0x1A00+n-1.
#include <vector>

#include "drivers/canopen/pdo.h"
#include "drivers/canopen/sdo_blocking.h"

namespace moth::drivers::canopen {

enum class PdoDirection : std::uint8_t { kReceive, kTransmit };  // as the device sees it

inline std::uint16_t pdo_communication_index(PdoDirection direction, int pdo_number) {
  return static_cast<std::uint16_t>((direction == PdoDirection::kReceive ? 0x1400 : 0x1800) +
                                    pdo_number - 1);
}
inline std::uint16_t pdo_mapping_index(PdoDirection direction, int pdo_number) {
  return static_cast<std::uint16_t>((direction == PdoDirection::kReceive ? 0x1600 : 0x1A00) +
                                    pdo_number - 1);
}

// pdo_number 1..4. Throws std::invalid_argument for another number.
std::vector<SdoWrite> pdo_configuration_writes(const PdoMapping& mapping, PdoDirection direction,
                                               int pdo_number);

}  // namespace moth::drivers::canopen
