#include "control/rbd/model.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace moth::control::rbd {

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kFreeFlyer:
      return "free-flyer";
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
  }
  return "?";
}

int frame_index(const Model& model, std::string_view name) {
  for (std::size_t i = 0; i < model.frames.size(); ++i) {
    if (model.frames[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int joint_index(const Model& model, std::string_view name) {
  for (std::size_t i = 0; i < model.joint_name.size(); ++i) {
    if (model.joint_name[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int require_frame(const Model& model, std::string_view name) {
  const int f = frame_index(model, name);
  if (f < 0) {
    throw std::invalid_argument(model.source + ": no frame (link) named '" + std::string(name) +
                                "' in robot '" + model.name + "'");
  }
  return f;
}

namespace {

// A virtual mass as an inertia in its body's frame: a point mass at the frame origin plus the
// given rotational inertia about it.
Inertia virtual_mass_inertia(const Model& model, const VirtualMass& vm) {
  const Frame& frame = model.frames[static_cast<std::size_t>(vm.frame)];
  const Matrix3 I_C = frame.placement.R * vm.rotational_inertia * frame.placement.R.transpose();
  return Inertia::from_com(vm.mass_kg, frame.placement.p, I_C);
}

void rebuild_inertia_with_virtual(Model& model) {
  model.inertia_with_virtual = model.inertia;
  for (const VirtualMass& vm : model.virtual_masses) {
    const int body = model.frames[static_cast<std::size_t>(vm.frame)].body;
    model.inertia_with_virtual[static_cast<std::size_t>(body)] += virtual_mass_inertia(model, vm);
  }
}

}  // namespace

int add_virtual_mass(Model& model, std::string_view frame_name, double mass_kg,
                     const Matrix3& rotational_inertia) {
  const int frame = require_frame(model, frame_name);
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    throw std::invalid_argument(model.source + ": virtual mass at '" + std::string(frame_name) +
                                "': expected a positive mass, got " + std::to_string(mass_kg));
  }
  if (!rotational_inertia.allFinite() ||
      !rotational_inertia.isApprox(rotational_inertia.transpose()) ||
      rotational_inertia.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() < 0.0) {
    throw std::invalid_argument(model.source + ": virtual mass at '" + std::string(frame_name) +
                                "': rotational inertia must be symmetric positive semi-definite");
  }
  VirtualMass vm;
  vm.frame = frame;
  vm.mass_kg = mass_kg;
  vm.rotational_inertia = rotational_inertia;
  model.virtual_masses.push_back(vm);
  rebuild_inertia_with_virtual(model);
  return static_cast<int>(model.virtual_masses.size()) - 1;
}

void clear_virtual_masses(Model& model) {
  model.virtual_masses.clear();
  rebuild_inertia_with_virtual(model);
}

}  // namespace moth::control::rbd
