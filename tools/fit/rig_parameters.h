#pragma once
// The slave rig's parameters a fit may free, by their key in the slave rig file
// (config/rig/slave-rig.yaml), and the rig as YAML: what a fit writes, and what it puts inline
// in each scenario it runs.
//   grip.stiffness / grip.damping   6-vectors [N/m x3, Nm/rad x3] / [N s/m x3, Nm s/rad x3]
//   slave_arm.time_constant_s       the arm's velocity lag T [s]
//   ft_sensor.noise_std             6-vector [N x3, Nm x3]
// A vector key takes the components it names (`axes`, 0-5): one free parameter may set x, y and
// z together (an isotropic grip).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "plant/rig/slave_rig.h"

namespace moth::tools::fit {

// The keys above, in the order the error message lists them.
const std::vector<std::string>& rig_parameter_keys();
// True for the keys that hold a 6-vector (which need `axes`).
bool rig_parameter_is_vector(const std::string& key);

// Sets `key` (components `axes` of a vector key) to `value`. The key must be one of
// rig_parameter_keys(); throws std::invalid_argument otherwise.
void set_rig_parameter(plant::SlaveRigModel& rig, const std::string& key,
                       const std::vector<int>& axes, double value);
// The value of `key` (its first component in `axes` for a vector key).
double get_rig_parameter(const plant::SlaveRigModel& rig, const std::string& key,
                         const std::vector<int>& axes);

// Every key of the slave rig file, as a mapping (slave_arm, grip, ft_sensor), numbers printed
// with 17 significant digits where a fit set them so a file read back gives the same doubles.
YAML::Node slave_rig_yaml(const plant::SlaveRigModel& rig);

// Writes the slave rig file: `header` lines as comments (each prefixed with "# "), then every
// key, each section with a comment on what it is. Throws std::runtime_error if it cannot write.
void write_slave_rig_file(const std::string& path, const plant::SlaveRigModel& rig,
                          const std::string& name, const std::vector<std::string>& header);

}  // namespace moth::tools::fit
