#pragma once
// The <collision> shapes of a URDF, per link name: the one part of a URDF that the rbd model
// (control/rbd/urdf_loader.h, which reads kinematics and inertia) does not carry. UrdfWorld
// turns them into ODE geoms. Configure time; throws std::runtime_error naming the file and
// the element on a shape ODE's plant cannot collide (mesh).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace moth::plant::ode {

struct UrdfCollision {
  enum class Shape : std::uint8_t { kBox, kSphere, kCylinder };
  std::string link;  // URDF link name
  Shape shape{Shape::kBox};
  Eigen::Isometry3d T_LC{Eigen::Isometry3d::Identity()};  // shape frame in the link frame
  Eigen::Vector3d size_m{Eigen::Vector3d::Zero()};  // box: x y z; sphere: r 0 0; cylinder: r len 0
  std::string name;                                 // URDF <collision name>, may be empty
};

// The URDF text at `path` (already accepted by control/rbd's loader), its collision shapes in
// link order of urdfdom's map (by name), each link's shapes in file order.
std::vector<UrdfCollision> load_urdf_collisions(const std::string& path);

}  // namespace moth::plant::ode
