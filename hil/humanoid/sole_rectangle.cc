#include "hil/humanoid/sole_rectangle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plant/ode/urdf_collisions.h"

namespace moth::hil {
namespace {

Eigen::Isometry3d isometry(const control::rbd::Transform& X) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = X.R;
  T.translation() = X.p;
  return T;
}

}  // namespace

control::humanoid::SoleRectangle sole_rectangle(const control::rbd::Model& model,
                                                const std::string& urdf_path,
                                                const std::string& sole_frame) {
  const int sole = control::rbd::require_frame(model, sole_frame);
  const control::rbd::Frame& sf = model.frames[static_cast<std::size_t>(sole)];
  const Eigen::Isometry3d sole_in_body = isometry(sf.placement);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_lo = kInf, x_hi = -kInf, y_lo = kInf, y_hi = -kInf;
  for (const plant::ode::UrdfCollision& c : plant::ode::load_urdf_collisions(urdf_path)) {
    if (c.shape != plant::ode::UrdfCollision::Shape::kBox) continue;
    const int link = control::rbd::frame_index(model, c.link);
    if (link < 0 || model.frames[static_cast<std::size_t>(link)].body != sf.body) continue;
    const Eigen::Isometry3d box_in_sole =
        sole_in_body.inverse() * isometry(model.frames[static_cast<std::size_t>(link)].placement) *
        c.T_LC;
    double z_lo = kInf, cx_lo = kInf, cx_hi = -kInf, cy_lo = kInf, cy_hi = -kInf;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner(((k & 1) ? 0.5 : -0.5) * c.size_m.x(),
                                   ((k & 2) ? 0.5 : -0.5) * c.size_m.y(),
                                   ((k & 4) ? 0.5 : -0.5) * c.size_m.z());
      const Eigen::Vector3d p = box_in_sole * corner;
      z_lo = std::min(z_lo, p.z());
      cx_lo = std::min(cx_lo, p.x());
      cx_hi = std::max(cx_hi, p.x());
      cy_lo = std::min(cy_lo, p.y());
      cy_hi = std::max(cy_hi, p.y());
    }
    if (std::abs(z_lo) > 1e-3) continue;  // not a box the sole stands on
    x_lo = std::min(x_lo, cx_lo);
    x_hi = std::max(x_hi, cx_hi);
    y_lo = std::min(y_lo, cy_lo);
    y_hi = std::max(y_hi, cy_hi);
  }
  if (!(x_hi > x_lo && y_hi > y_lo)) {
    throw std::runtime_error(urdf_path + ": frame '" + sole_frame +
                             "': no collision box on its link has its bottom face in the sole "
                             "plane, so the sole's support rectangle is unknown");
  }
  return {x_lo, x_hi, y_lo, y_hi};
}

}  // namespace moth::hil
