#pragma once
// URDF -> Model (configure time; allocates and throws). The one URDF reader of moth: control
// and plant/ode (which builds its ODE world from the Model) both load through it.
//
// Read with urdfdom. Supported joints: revolute, continuous, prismatic, fixed; the root link
// becomes the free-flyer base. Fixed joints are merged: the child link's inertia is added to
// the parent body and the link stays as a named frame. Bodies and movable joints come in
// depth-first pre-order of the tree, siblings in the order urdfdom lists them (alphabetical by
// joint name). Joint axes are normalised ("0 0 2" is "0 0 1"); a zero axis is refused.
//
// Mass properties are checked where physics needs them, not per link:
//   - per link: a mass that is negative or not finite, a tensor entry that is not finite;
//   - per merged body (a moving link with the links fixed to it): its rotational inertia about
//     its centre of mass must be positive semi-definite and should obey the triangle inequality
//     (UrdfOptions::inertia_triangle: a warning by default, as public files break it, e.g.
//     Romeo's right arm; an error on request). A point mass (mass > 0, zero tensor) is a valid
//     link and a valid body;
//   - the whole tree: the mass matrix at q = 0 must be positive definite. It is factorised from
//     the leaves up, so a failing pivot names the joint whose moving subtree has no inertia about
//     (or mass along) its axis, e.g. a point mass on the joint axis.
// A massless leaf chain (a joint whose child link and everything below it has no mass) makes M
// singular; UrdfOptions::massless_joints says what to do with it. <mimic> joints are locked by
// default (UrdfOptions::mimic_joints); see README.md for why they are not coupled.
//
// A bad file gets a UrdfError naming the file, the line and the element: unreadable or
// malformed XML, a joint type that is unknown or unsupported (floating, planar), a closed loop
// (a link that is the child of two joints, or no root), a zero joint axis, an inverted position
// range, a <mimic> of an unknown joint, and the mass checks above. urdfdom's own complaints are
// passed on verbatim.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "control/rbd/model.h"

namespace moth::control::rbd {

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What to do with a joint whose moving subtree has no mass at all (e.g. finger chains whose
// links carry <inertial> with mass 0).
enum class MasslessJoints : std::uint8_t {
  kLock,        // hold it at q = 0 as a fixed joint (Model::locked_joints)
  kRegularize,  // keep the DOF, give each massless body a small inertia, warn (Model::warnings)
  kError,       // refuse the file
};

enum class MimicJoints : std::uint8_t {
  kLock,         // hold it at offset + multiplier x 0 (the master's reference position)
  kIndependent,  // ignore <mimic>: an independent DOF (warned)
};

// A body whose principal moments break the triangle inequality (no rigid body has them, but M
// stays positive definite): warn (Model::warnings) or refuse.
enum class InertiaTriangle : std::uint8_t { kWarn, kError };

struct UrdfOptions {
  MasslessJoints massless_joints{MasslessJoints::kLock};
  MimicJoints mimic_joints{MimicJoints::kLock};
  InertiaTriangle inertia_triangle{InertiaTriangle::kWarn};
  // kRegularize: each massless body gets this mass at its joint origin, with rotational
  // inertia mass x radius^2 about every axis (1 g, 1 cm: 1e-7 kg m^2, a finger phalanx's order).
  double regularization_mass_kg{1e-3};
  double regularization_radius_m{0.01};
};

// "lock" | "regularize" | "error", and "lock" | "independent". Throw std::invalid_argument
// naming the accepted values.
[[nodiscard]] MasslessJoints parse_massless_joints(std::string_view text);
[[nodiscard]] MimicJoints parse_mimic_joints(std::string_view text);
[[nodiscard]] const char* massless_joints_name(MasslessJoints value);
[[nodiscard]] const char* mimic_joints_name(MimicJoints value);

[[nodiscard]] Model load_urdf_file(const std::string& path, const UrdfOptions& options = {});
// source names the text in messages (a file name, or e.g. "<string>").
[[nodiscard]] Model load_urdf_string(const std::string& xml, const std::string& source,
                                     const UrdfOptions& options = {});

}  // namespace moth::control::rbd
