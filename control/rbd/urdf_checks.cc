#include "control/rbd/urdf_checks.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "control/rbd/configuration.h"
#include "control/rbd/data.h"
#include "control/rbd/dynamics.h"
#include "control/rbd/urdf_loader.h"

namespace moth::control::rbd::urdf_detail {
namespace {

const std::string& frame_name(const Model& model, int frame) {
  return model.frames[static_cast<std::size_t>(frame)].name;
}

const std::string& body_link(const Model& model, int body) {
  return frame_name(model, model.body_link_frame[static_cast<std::size_t>(body)]);
}

}  // namespace

void check_body_inertias(const Model& model, const std::vector<LinkMass>& links,
                         const Locator& at_link, bool triangle_is_error,
                         std::vector<std::string>& warnings) {
  for (int b = 0; b < model.nbodies; ++b) {
    double mass = 0.0;
    Vector3 first_moment = Vector3::Zero();
    std::vector<const LinkMass*> parts;
    for (const LinkMass& link : links) {
      if (model.frames[static_cast<std::size_t>(link.frame)].body != b) continue;
      parts.push_back(&link);
      mass += link.mass_kg;
      first_moment += link.mass_kg * link.com_B;
    }
    if (parts.empty()) continue;
    const Vector3 com = mass > 0.0 ? Vector3(first_moment / mass) : Vector3::Zero();
    Matrix3 I_C = Matrix3::Zero();
    for (const LinkMass* link : parts) {
      const Vector3 d = link->com_B - com;
      I_C +=
          link->I_C_B + link->mass_kg * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
    }
    // A rigid body's principal moments are >= 0 and each is at most the sum of the other two:
    // I_x = sum m (y^2 + z^2) <= sum m (2 x^2 + y^2 + z^2) = I_y + I_z. Zero is allowed (a point
    // mass). The slack, 1e-9 of the trace, covers the eigen-solver's rounding and tensors printed
    // to ~9 digits.
    const Vector3 moments =
        Eigen::SelfAdjointEigenSolver<Matrix3>(I_C, Eigen::EigenvaluesOnly).eigenvalues();
    const double slack = 1e-9 * std::abs(I_C.trace());
    const bool semi_definite = moments(0) >= -slack;
    const bool triangle = moments(2) <= moments(0) + moments(1) + slack;
    if (semi_definite && triangle) continue;
    std::ostringstream os;
    if (parts.size() == 1) {
      os << at_link(frame_name(model, parts[0]->frame)) << " <inertial> <inertia>: ";
    } else {
      os << at_link(body_link(model, b)) << ": the inertia of the body it forms with the links "
         << "fixed to it (";
      for (std::size_t k = 0; k < parts.size(); ++k) {
        os << (k == 0 ? "'" : ", '") << frame_name(model, parts[k]->frame) << "'";
      }
      os << "): ";
    }
    if (!semi_definite) {
      os << "not positive semi-definite";
    } else {
      os << "breaks the triangle inequality, the largest principal moment exceeds the sum of "
            "the other two";
    }
    os << " (principal moments " << moments(0) << ", " << moments(1) << ", " << moments(2)
       << " kg m^2 about the centre of mass)";
    if (!semi_definite || triangle_is_error) throw UrdfError(os.str());
    warnings.push_back(os.str() + "; loaded anyway (inertia_triangle: warn)");
  }
}

void check_mass_matrix(const Model& model, const Locator& at_link, const Locator& at_joint) {
  Data data(model);
  Eigen::VectorXd q(model.nq);
  neutral_configuration(model, q);
  crba(model, data, q);
  const Eigen::MatrixXd& M = data.M;
  const double max_diagonal = M.diagonal().maxCoeff();
  // Eliminating from the last coordinate up is Featherstone's L^T D L factorisation: bodies come
  // in pre-order, so the pivot of joint k is what its whole moving subtree puts about (along)
  // its axis, the articulated inertia. A pivot that is zero relative to the joint's own diagonal
  // entry or to the largest one (1e-9 and 1e-12: far below any real link's share, far above
  // rounding) means M is singular.
  Eigen::MatrixXd A = M;
  for (int k = model.nv - 1; k >= 0; --k) {
    const double pivot = A(k, k);
    if (pivot > 1e-9 * M(k, k) && pivot > 1e-12 * max_diagonal && std::isfinite(pivot)) {
      A.topLeftCorner(k, k).noalias() -= A.col(k).head(k) * A.row(k).head(k) / pivot;
      continue;
    }
    std::ostringstream os;
    if (k < 6) {
      os << at_link(model.frames[0].name)
         << " (the floating base): the mass matrix at q = 0 is singular in base coordinate " << k
         << ": the robot as a whole has no inertia in that direction (e.g. all its mass in one "
            "point or on one line)";
    } else {
      const int body = k - 5;
      const bool prismatic =
          model.joint_type[static_cast<std::size_t>(body)] == JointType::kPrismatic;
      os << at_joint(model.joint_name[static_cast<std::size_t>(body - 1)]) << " (moving link '"
         << body_link(model, body) << "'): the mass matrix at q = 0 is singular: what the joint "
         << "moves has no " << (prismatic ? "mass along" : "inertia about") << " its axis (pivot "
         << pivot << " of M_jj = " << M(k, k) << (prismatic ? " kg" : " kg m^2")
         << "), e.g. a point mass on the axis, or massless links between joints on one axis";
    }
    throw UrdfError(os.str());
  }
}

}  // namespace moth::control::rbd::urdf_detail
