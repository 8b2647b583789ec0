#pragma once
// A URDF robot as ODE rigid bodies and joints: one free-floating root (or a root fixed to the
// world), one hinge or slider per movable URDF joint, fixed-joint children merged into their
// parent body. The humanoid plant adds contacts and joint servos on top of this; control/rbd
// uses it as an independent dynamics oracle.
//
// Conventions (those of URDF):
//   - joint order: movable joints (revolute, continuous, prismatic) in depth-first pre-order of
//     the tree, siblings in the order urdfdom lists them (alphabetical by joint name);
//   - link order: every link, fixed-joint frames included, in the same traversal (0 = root);
//   - q = 0 is the URDF zero pose; q > 0 turns (slides) the child about (along) +axis, the
//     axis being given in the joint frame; tau > 0 pushes q positive;
//   - continuous joints read back wrapped to (-pi, pi];
//   - every pose and velocity is in world coordinates; velocities are those of the link frame
//     origin, not of its centre of mass.
//
// ODE needs each body's centre of mass at the body position, so a body sits at the COM of its
// link group (the link plus the links fixed to it) with the axes of that group's first link;
// link frames are converted to and from it. The RT-path members (step, set_joint_torques, the
// Ref-taking readers, link_state, base_state, set_state) do not allocate.
#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "plant/ode/urdf_tree.h"

namespace moth::plant::ode {

struct UrdfWorldOptions {
  double gravity_mps2 = 9.81;        // along -z of the world
  bool fixed_base = false;           // weld the root body to the world at its set_state pose
  bool enable_joint_limits = false;  // URDF <limit> lower/upper as ODE stops (not continuous)
};

class UrdfWorld {
 public:
  // Loads the URDF and builds the world at the zero pose, root frame at the world origin.
  // Throws std::runtime_error naming the file and the URDF element on bad input, including a
  // moving link group (a link moved by a joint, or the root, with the links fixed to it) that
  // has no <inertial>.
  UrdfWorld(const std::string& urdf_path, const UrdfWorldOptions& options);
  ~UrdfWorld();
  UrdfWorld(const UrdfWorld&) = delete;
  UrdfWorld& operator=(const UrdfWorld&) = delete;

  std::size_t joint_count() const { return joints_.size(); }
  const std::string& joint_name(std::size_t i) const;
  int joint_index(std::string_view name) const;  // -1 if none
  std::size_t link_count() const { return tree_.links.size(); }
  const std::string& link_name(std::size_t i) const { return tree_.links[i].name; }
  int link_index(std::string_view name) const;    // -1 if none
  const UrdfTree& tree() const { return tree_; }  // limits, inertias, structure

  // Base = URDF root link: pose of the root link frame (not its COM) in world, linear velocity
  // of its origin and angular velocity, both in world coordinates. Sets every body's pose and
  // velocity consistently by forward kinematics through the tree. With fixed_base the root is
  // re-welded where it is put (give it zero velocity: the weld removes any at the next step).
  void set_state(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& quat_WB,
                 const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_W,
                 const Eigen::VectorXd& q_joints, const Eigen::VectorXd& qd_joints);
  // Joint torques (N m) or forces (N), applied at every following step until changed.
  void set_joint_torques(const Eigen::VectorXd& tau);
  void step(double dt_s);  // dWorldStep

  Eigen::VectorXd joint_positions() const;                      // allocates; see the Ref overloads
  Eigen::VectorXd joint_velocities() const;                     // allocates
  void joint_positions(Eigen::Ref<Eigen::VectorXd> q) const;    // size joint_count()
  void joint_velocities(Eigen::Ref<Eigen::VectorXd> qd) const;  // size joint_count()
  void base_state(Eigen::Vector3d& p_WB, Eigen::Quaterniond& quat_WB, Eigen::Vector3d& v_WB_W,
                  Eigen::Vector3d& w_WB_W) const;
  // Pose of a link frame (URDF link origin) in world and the velocity of that origin.
  void link_state(std::size_t link_index, Eigen::Vector3d& p_WL, Eigen::Quaterniond& quat_WL,
                  Eigen::Vector3d& v_WL_W, Eigen::Vector3d& w_WL_W) const;

  // Whole-robot figures from the ODE bodies' state.
  double total_mass_kg() const { return total_mass_kg_; }
  void center_of_mass(Eigen::Vector3d& p_WC, Eigen::Vector3d& v_WC_W) const;
  // Linear momentum (kg m/s) and angular momentum about the world origin (kg m^2/s).
  void momentum(Eigen::Vector3d& linear_W, Eigen::Vector3d& angular_W) const;

  dWorldID world() const { return world_; }
  // ODE body of the link. Links attached by fixed joints share their parent's body (so the
  // body of l_sole is that of l_foot); the body's position is the group COM, not the link
  // origin.
  dBodyID body(std::size_t link_index) const;
  std::size_t body_count() const { return bodies_.size(); }
  // Collision geometry (URDF <collision> box, sphere, cylinder) attached to the bodies, in one
  // space. Nothing collides until the plant calls dSpaceCollide.
  dSpaceID space() const { return space_; }
  dJointID joint(std::size_t i) const { return joints_[i].id; }

 private:
  struct Body {
    dBodyID id{nullptr};
    int group_link{-1};                              // link whose axes the body takes
    Eigen::Vector3d com_G{Eigen::Vector3d::Zero()};  // COM in the group link's frame
    double mass_kg{0.0};
  };
  struct LinkPlacement {
    int body{-1};
    Eigen::Isometry3d T_GL{Eigen::Isometry3d::Identity()};  // link frame in the group frame
  };
  struct Joint {
    dJointID id{nullptr};
    int link{-1};  // child link
    bool prismatic{false};
  };

  void build_bodies();
  void build_joints_and_geoms();
  void apply_forward_kinematics(const Eigen::Isometry3d& T_WB, const Eigen::Vector3d& v_WB_W,
                                const Eigen::Vector3d& w_WB_W, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd);

  UrdfTree tree_;
  UrdfWorldOptions options_;
  dWorldID world_{nullptr};
  dSpaceID space_{nullptr};
  dJointID base_weld_{nullptr};
  std::vector<Body> bodies_;
  std::vector<LinkPlacement> placement_;  // per link
  std::vector<Joint> joints_;             // per movable joint
  Eigen::VectorXd tau_;
  double total_mass_kg_{0.0};
  // set_state scratch, sized at construction: each link's frame and origin velocity in world.
  std::vector<Eigen::Isometry3d> T_WL_;
  std::vector<Eigen::Vector3d> v_WL_W_;
  std::vector<Eigen::Vector3d> w_WL_W_;
};

}  // namespace moth::plant::ode
