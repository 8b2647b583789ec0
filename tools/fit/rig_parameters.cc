#include "tools/fit/rig_parameters.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace moth::tools::fit {
namespace {

control::Vector6* vector_of(plant::SlaveRigModel& rig, const std::string& key) {
  if (key == "grip.stiffness") return &rig.grip.stiffness;
  if (key == "grip.damping") return &rig.grip.damping;
  if (key == "ft_sensor.noise_std") return &rig.ft.noise_std;
  return nullptr;
}

// Shortest text that reads back as the same double.
std::string exact(double v) {
  char buffer[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

std::string flow(const control::Vector6& v) {
  std::string out = "[";
  for (int i = 0; i < 6; ++i) out += (i == 0 ? "" : ", ") + exact(v(i));
  return out + "]";
}

YAML::Node sequence(const control::Vector6& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < 6; ++i) n.push_back(exact(v(i)));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

}  // namespace

const std::vector<std::string>& rig_parameter_keys() {
  static const std::vector<std::string> keys = {"grip.stiffness", "grip.damping",
                                                "slave_arm.time_constant_s", "ft_sensor.noise_std"};
  return keys;
}

bool rig_parameter_is_vector(const std::string& key) { return key != "slave_arm.time_constant_s"; }

void set_rig_parameter(plant::SlaveRigModel& rig, const std::string& key,
                       const std::vector<int>& axes, double value) {
  if (key == "slave_arm.time_constant_s") {
    rig.arm.time_constant_s = value;
    return;
  }
  control::Vector6* v = vector_of(rig, key);
  if (v == nullptr) throw std::invalid_argument("not a slave rig parameter: " + key);
  for (int axis : axes) (*v)(axis) = value;
}

double get_rig_parameter(const plant::SlaveRigModel& rig, const std::string& key,
                         const std::vector<int>& axes) {
  if (key == "slave_arm.time_constant_s") return rig.arm.time_constant_s;
  control::Vector6* v = vector_of(const_cast<plant::SlaveRigModel&>(rig), key);
  if (v == nullptr || axes.empty())
    throw std::invalid_argument("not a slave rig parameter: " + key);
  return (*v)(axes.front());
}

YAML::Node slave_rig_yaml(const plant::SlaveRigModel& rig) {
  YAML::Node root(YAML::NodeType::Map);
  root["slave_arm"]["time_constant_s"] = exact(rig.arm.time_constant_s);
  root["slave_arm"]["max_speed"] = sequence(rig.arm.max_speed);
  root["grip"]["stiffness"] = sequence(rig.grip.stiffness);
  root["grip"]["damping"] = sequence(rig.grip.damping);
  root["ft_sensor"]["bias"] = sequence(rig.ft.bias);
  root["ft_sensor"]["noise_std"] = sequence(rig.ft.noise_std);
  root["ft_sensor"]["resolution"] = sequence(rig.ft.resolution);
  root["ft_sensor"]["range"] = sequence(rig.ft.range);
  root["ft_sensor"]["seed"] = rig.ft.seed;
  return root;
}

void write_slave_rig_file(const std::string& path, const plant::SlaveRigModel& rig,
                          const std::string& name, const std::vector<std::string>& header) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the fitted rig file");
  for (const std::string& line : header) out << (line.empty() ? "#" : "# " + line) << "\n";
  out << "#\n# Written by moth fit: edit the fit file and run it again rather than this file. What "
         "each\n"
      << "# value stands for and where it comes from: plant/rig/README.md (\"Slave arm, grip and "
         "F/T\n"
      << "# sensor\").\n"
      << "name: " << name << "\n"
      << "slave_arm:\n"
      << "  # First-order lag of the end effector's velocity behind v_s,c [s].\n"
      << "  time_constant_s: " << exact(rig.arm.time_constant_s) << "\n"
      << "  # Commanded-speed limits [m/s x3, rad/s x3]; exceeding one trips the arm (a fault).\n"
      << "  max_speed: " << flow(rig.arm.max_speed) << "\n"
      << "grip:\n"
      << "  # The chain hand - grasp - F/T sensor - grip as one spring-damper [N/m x3, Nm/rad x3]\n"
      << "  # and [N s/m x3, Nm s/rad x3].\n"
      << "  stiffness: " << flow(rig.grip.stiffness) << "\n"
      << "  damping: " << flow(rig.grip.damping) << "\n"
      << "ft_sensor:\n"
      << "  # Residual offset after taring [N x3, Nm x3].\n"
      << "  bias: " << flow(rig.ft.bias) << "\n"
      << "  # White noise per 1 kHz sample, standard deviation.\n"
      << "  noise_std: " << flow(rig.ft.noise_std) << "\n"
      << "  # One count of the converter.\n"
      << "  resolution: " << flow(rig.ft.resolution) << "\n"
      << "  # Rated range; beyond it the reading saturates: an overload fault.\n"
      << "  range: " << flow(rig.ft.range) << "\n"
      << "  seed: " << rig.ft.seed << "\n";
  if (!out) throw std::runtime_error(path + ": writing the fitted rig file failed");
}

}  // namespace moth::tools::fit
