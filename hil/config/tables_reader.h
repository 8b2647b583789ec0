#pragma once
// tables: the X-Y and HEXA tables of the rig as servos, plant::TableServoModel.
//   tables: {file: ../rig/tables.yaml, xy_table: {response: {transport_delay_s: 0.003}}}
//   xy_table:   {response: {...}, min_m: [x, y], max_m: [x, y], max_speed_mps: [x, y]}
//   hexa_table: {response: {...}, min: [6], max: [6], max_speed: [6]}   # m, rad; m/s, rad/s
//   response:   {transport_delay_s: 0.002, dynamics: none | first_order | second_order,
//                time_constant_s: ..., natural_frequency_hz: ..., damping_ratio: ...}
// Starts from TableServoModel{}'s defaults; the file first, inline keys override it. Validated
// where read (the checks of plant::validate(TableServoModel)): each error at its key.
#include "hil/config/reader.h"
#include "plant/rig/table_servo.h"

namespace moth::hil::config {

plant::TableServoModel read_tables(Map& map, const Document& doc);

}  // namespace moth::hil::config
