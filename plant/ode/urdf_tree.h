#pragma once
// A URDF kinematic tree as plain data: links in depth-first order with their parent joint,
// inertia and collision shapes, validated once at load time. UrdfWorld builds ODE bodies from
// it; nothing here touches ODE.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace moth::plant::ode {

enum class UrdfJointType : std::uint8_t { kRoot, kFixed, kRevolute, kContinuous, kPrismatic };

struct UrdfCollision {
  enum class Shape : std::uint8_t { kBox, kSphere, kCylinder };
  Shape shape{Shape::kBox};
  Eigen::Isometry3d T_LC{Eigen::Isometry3d::Identity()};  // shape frame in the link frame
  Eigen::Vector3d size_m{Eigen::Vector3d::Zero()};  // box: x y z; sphere: r 0 0; cylinder: r len 0
  std::string name;                                 // URDF <collision name>, may be empty
};

struct UrdfLink {
  std::string name;
  int parent{-1};  // parent link index; -1: root
  // The joint from the parent: its URDF name ("" for the root), type, and origin (the parent
  // link frame to the joint frame, which is the child link frame at q = 0).
  std::string joint_name;
  UrdfJointType joint_type{UrdfJointType::kRoot};
  Eigen::Isometry3d T_PJ{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d axis_J{Eigen::Vector3d::UnitZ()};  // unit; joint frame (= child frame)
  int movable_index{-1};  // index among movable joints; -1: root or fixed
  // <limit>: position range (rad or m; -inf/+inf for continuous), speed and effort (N m or N).
  double lower{0.0}, upper{0.0}, velocity{0.0}, effort{0.0};
  // <inertial>: none when mass_kg == 0 (a frame-only link).
  bool has_inertial{false};
  double mass_kg{0.0};
  Eigen::Vector3d com_L{Eigen::Vector3d::Zero()};          // centre of mass, link frame
  Eigen::Matrix3d inertia_com_L{Eigen::Matrix3d::Zero()};  // about the COM, link axes
  std::vector<UrdfCollision> collisions;
};

struct UrdfTree {
  std::string source;            // file path, for messages
  std::vector<UrdfLink> links;   // depth-first pre-order; links[0] is the root
  std::vector<int> joint_links;  // movable joint i -> index of its child link

  [[nodiscard]] int link_index(std::string_view name) const;
  [[nodiscard]] int joint_index(std::string_view name) const;
};

// Reads and validates a URDF file. Children are visited in the order urdfdom lists them (it
// keeps joints in a name-sorted map, so siblings come in alphabetical order of their joint
// names). Throws std::runtime_error naming the file and the element on: an unreadable file, a
// file urdfdom rejects (its message is included), a 'floating' or 'planar' joint, a zero
// joint axis, a mass that is not positive and finite, an inertia that is not positive
// definite or breaks the triangle inequality, or an unsupported collision geometry (mesh).
UrdfTree load_urdf_tree(const std::string& urdf_path);

}  // namespace moth::plant::ode
