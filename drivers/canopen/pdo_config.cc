#include "drivers/canopen/pdo_config.h"

#include <stdexcept>
#include <string>

namespace moth::drivers::canopen {

std::vector<SdoWrite> pdo_configuration_writes(const PdoMapping& mapping, PdoDirection direction,
                                               int pdo_number) {
  if (pdo_number < 1 || pdo_number > 4) {
    throw std::invalid_argument("PDO number " + std::to_string(pdo_number) + ": expected 1..4");
  }
  const std::uint16_t comm = pdo_communication_index(direction, pdo_number);
  const std::uint16_t map = pdo_mapping_index(direction, pdo_number);
  std::vector<SdoWrite> writes;
  writes.push_back({comm, 1, mapping.cob_id | kPdoCobIdInvalid, 4, "PDO COB-ID (disable)"});
  writes.push_back({map, 0, 0, 1, "PDO mapping count (clear)"});
  for (std::size_t i = 0; i < mapping.entry_count; ++i) {
    writes.push_back({map, static_cast<std::uint8_t>(i + 1), mapping.entries[i].mapping_word(), 4,
                      "PDO mapping entry"});
  }
  writes.push_back({map, 0, mapping.entry_count, 1, "PDO mapping count"});
  writes.push_back({comm, 2, mapping.transmission_type, 1, "PDO transmission type"});
  writes.push_back({comm, 1, mapping.cob_id, 4, "PDO COB-ID (enable)"});
  return writes;
}

}  // namespace moth::drivers::canopen
