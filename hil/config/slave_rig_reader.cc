#include "hil/config/slave_rig_reader.h"

#include <cstdint>
#include <limits>

#include "hil/config/layered.h"
#include "hil/config/vector_values.h"

namespace moth::hil::config {
namespace {

void read_rig_keys(Map& map, const Document&, plant::SlaveRigModel& m) {
  (void)map.string_or("name", "");
  if (auto arm = map.map_if("slave_arm")) {
    m.arm.time_constant_s =
        arm->number_or("time_constant_s", m.arm.time_constant_s, Range::non_negative());
    (void)read_vector<6>(*arm, "max_speed", m.arm.max_speed, Range::positive());
    arm->done();
  }
  if (auto grip = map.map_if("grip")) {
    (void)read_vector<6>(*grip, "stiffness", m.grip.stiffness, Range::non_negative());
    (void)read_vector<6>(*grip, "damping", m.grip.damping, Range::non_negative());
    grip->done();
  }
  if (auto ft = map.map_if("ft_sensor")) {
    (void)read_vector<6>(*ft, "bias", m.ft.bias, Range::any());
    (void)read_vector<6>(*ft, "noise_std", m.ft.noise_std, Range::non_negative());
    (void)read_vector<6>(*ft, "resolution", m.ft.resolution, Range::non_negative());
    (void)read_vector<6>(*ft, "range", m.ft.range, Range::positive());
    m.ft.seed = static_cast<std::uint64_t>(
        ft->integer_or("seed", static_cast<long>(m.ft.seed), 0, std::numeric_limits<long>::max()));
    ft->done();
  }
}

}  // namespace

plant::SlaveRigModel read_slave_rig(Map& map, const Document& doc) {
  plant::SlaveRigModel model;
  read_layered(map, doc, model, read_rig_keys);
  return model;
}

}  // namespace moth::hil::config
