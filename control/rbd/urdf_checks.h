#pragma once
// Internal to the URDF loader: the mass checks on an assembled Model (urdf_loader.h says which
// and why). Configure time; they throw UrdfError.
#include <functional>
#include <string>
#include <vector>

#include "control/rbd/model.h"

namespace moth::control::rbd::urdf_detail {

// One link's <inertial>, in the frame of the body it was merged into.
struct LinkMass {
  int frame{-1};
  double mass_kg{0.0};
  Vector3 com_B{Vector3::Zero()};  // centre of mass, body frame
  Matrix3 I_C_B{Matrix3::Zero()};  // about the centre of mass, body axes [kg m^2]
};

// "file:line: link 'name'" / "file:line: joint 'name'", for messages.
using Locator = std::function<std::string(const std::string& name)>;

// Each body's rotational inertia about its centre of mass, summed from its links by the
// parallel-axis theorem: positive semi-definite (else UrdfError), and the largest principal
// moment at most the sum of the other two (else UrdfError if triangle_is_error, a warning in
// `warnings` otherwise: M stays positive definite, only the data is physically impossible).
void check_body_inertias(const Model& model, const std::vector<LinkMass>& links,
                         const Locator& at_link, bool triangle_is_error,
                         std::vector<std::string>& warnings);

// M at q = 0 is positive definite; a failing pivot (factorising from the leaves up) names the
// joint, or the floating base.
void check_mass_matrix(const Model& model, const Locator& at_link, const Locator& at_joint);

}  // namespace moth::control::rbd::urdf_detail
