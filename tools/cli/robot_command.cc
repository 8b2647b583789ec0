// moth robot info FILE.urdf [--massless lock|regularize|error] [--mimic lock|independent]
// [--inertia-triangle warn|error]: a
// quick check of a robot model (any valid URDF): DOF, total mass, the centre of mass at the zero
// pose, the joints with their limits, the joints the loader locked (mimic joints, massless leaf
// chains) or regularised, and the frames. Loader warnings go to stderr. A file the loader
// rejects prints its error and exits with status 1.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "control/rbd/center_of_mass.h"
#include "control/rbd/configuration.h"
#include "control/rbd/data.h"
#include "control/rbd/kinematics.h"
#include "control/rbd/urdf_loader.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

namespace rbd = moth::control::rbd;

std::string number(double x, const char* format) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, x);
  return buffer;
}

void print_locked_joints(const rbd::Model& model) {
  std::size_t mimic = 0;
  for (const rbd::LockedJoint& lock : model.locked_joints) {
    mimic += lock.reason == rbd::LockReason::kMimic ? 1 : 0;
  }
  std::printf(
      "locked joints (%zu: %zu mimic, %zu massless), rigid at the given position, not in "
      "q:\n",
      model.locked_joints.size(), mimic, model.locked_joints.size() - mimic);
  int width = 4;
  for (const rbd::LockedJoint& lock : model.locked_joints) {
    width = std::max(width, static_cast<int>(lock.name.size()));
  }
  for (const rbd::LockedJoint& lock : model.locked_joints) {
    std::printf("  %-*s  %-10s  at %9.4f  ", width, lock.name.c_str(),
                rbd::joint_type_name(lock.type), lock.position);
    if (lock.reason == rbd::LockReason::kMimic) {
      std::printf("mimic of '%s' (q = %g q_master + %g, master at its reference 0)\n",
                  lock.master.c_str(), lock.multiplier, lock.offset);
    } else {
      std::printf("massless: nothing it moves has mass\n");
    }
  }
}

void print_robot_info(const rbd::Model& model) {
  rbd::Data data(model);
  Eigen::VectorXd q(model.nq);
  rbd::neutral_configuration(model, q);
  rbd::center_of_mass(model, data, q);  // also places every frame at the zero pose
  const std::string& root = model.frames[0].name;

  std::printf("robot '%s' (%s)\n", model.name.c_str(), model.source.c_str());
  std::printf("  DOF: %d joints, plus the 6 of the free-flyer base (nq = %d, nv = %d)\n",
              model.njoints, model.nq, model.nv);
  std::printf("  total mass: %.3f kg in %d bodies (%zu links; fixed and locked links merged)\n",
              model.mass_kg, model.nbodies, model.frames.size());
  if (model.regularization_mass_kg > 0.0) {
    std::printf("  of which %.3f kg added by regularisation (%zu massless bodies)\n",
                model.regularization_mass_kg, model.regularized_bodies.size());
  }
  std::printf(
      "  centre of mass at the zero pose: (%.4f, %.4f, %.4f) m in the root link frame "
      "'%s'\n",
      data.com_W.x(), data.com_W.y(), data.com_W.z(), root.c_str());

  std::size_t width = 4;
  for (const std::string& name : model.joint_name) width = std::max(width, name.size());
  for (const rbd::Frame& frame : model.frames) width = std::max(width, frame.name.size());
  const int w = static_cast<int>(width);

  std::printf("joints (%d), in q/v order; limits in rad or m, rad/s or m/s, N m or N:\n",
              model.njoints);
  std::printf("  %3s  %-*s  %-10s  %-22s  %9s  %9s  %9s  %9s\n", "#", w, "name", "type", "axis",
              "lower", "upper", "velocity", "effort");
  for (int j = 0; j < model.njoints; ++j) {
    const std::size_t b = static_cast<std::size_t>(j + 1);
    const rbd::JointLimits& lim = model.limits[b - 1];
    const rbd::Vector3& axis = model.joint_axis[b];
    char axis_text[64];
    std::snprintf(axis_text, sizeof(axis_text), "(%6.3f %6.3f %6.3f)", axis.x(), axis.y(),
                  axis.z());
    std::printf("  %3d  %-*s  %-10s  %-22s  %9s  %9s  %9s  %9s\n", j, w,
                model.joint_name[b - 1].c_str(), rbd::joint_type_name(model.joint_type[b]),
                axis_text, number(lim.lower, "%.4f").c_str(), number(lim.upper, "%.4f").c_str(),
                number(lim.velocity, "%.3f").c_str(), number(lim.effort, "%.2f").c_str());
  }

  print_locked_joints(model);
  if (!model.regularized_bodies.empty()) {
    std::printf("regularised (massless) bodies (%zu), moved by:", model.regularized_bodies.size());
    for (const int b : model.regularized_bodies) {
      std::printf(" %s", model.joint_name[static_cast<std::size_t>(b - 1)].c_str());
    }
    std::printf("\n");
  }

  std::printf("frames (%zu), one per link; position at the zero pose in '%s' (m):\n",
              model.frames.size(), root.c_str());
  std::printf("  %3s  %-*s  %-*s  %-8s  %s\n", "#", w, "name", w, "on body of", "attached",
              "position");
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const rbd::Frame& frame = model.frames[f];
    const std::size_t body_frame =
        static_cast<std::size_t>(model.body_link_frame[static_cast<std::size_t>(frame.body)]);
    const bool defines_body = body_frame == f;
    const rbd::Vector3& p = data.oMf[f].p;
    std::printf("  %3zu  %-*s  %-*s  %-8s  (%8.4f %8.4f %8.4f)\n", f, w, frame.name.c_str(), w,
                model.frames[body_frame].name.c_str(), defines_body ? "moving" : "fixed", p.x(),
                p.y(), p.z());
  }
}

}  // namespace

void add_robot_command(CLI::App& app) {
  CLI::App* robot = app.add_subcommand("robot", "Robot models (URDF)");
  robot->require_subcommand(1);
  CLI::App* info = robot->add_subcommand(
      "info", "Print DOF, total mass, frames, joint limits and the zero-pose centre of mass");
  auto path = std::make_shared<std::string>();
  auto massless = std::make_shared<std::string>("lock");
  auto mimic = std::make_shared<std::string>("lock");
  info->add_option("file", *path, "URDF file")->required();
  info->add_option("--massless", *massless,
                   "Joints that move only massless links: lock (hold at 0), regularize (keep, "
                   "small inertia) or error")
      ->check(CLI::IsMember({"lock", "regularize", "error"}))
      ->capture_default_str();
  info->add_option("--mimic", *mimic,
                   "<mimic> joints: lock (at offset + multiplier x 0) or independent (a DOF)")
      ->check(CLI::IsMember({"lock", "independent"}))
      ->capture_default_str();
  auto triangle = std::make_shared<std::string>("warn");
  info->add_option("--inertia-triangle", *triangle,
                   "Bodies whose principal moments break the triangle inequality: warn or error")
      ->check(CLI::IsMember({"warn", "error"}))
      ->capture_default_str();
  info->callback([path, massless, mimic, triangle] {
    rbd::Model model;
    try {
      rbd::UrdfOptions options;
      options.massless_joints = rbd::parse_massless_joints(*massless);
      options.mimic_joints = rbd::parse_mimic_joints(*mimic);
      options.inertia_triangle =
          *triangle == "error" ? rbd::InertiaTriangle::kError : rbd::InertiaTriangle::kWarn;
      model = rbd::load_urdf_file(*path, options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "moth robot info: %s\n", e.what());
      throw CLI::RuntimeError(1);
    }
    for (const std::string& warning : model.warnings) {
      std::fprintf(stderr, "moth robot info: warning: %s\n", warning.c_str());
    }
    std::printf("loader: massless joints: %s, mimic joints: %s\n", massless->c_str(),
                mimic->c_str());
    print_robot_info(model);
  });
}

}  // namespace moth::cli
