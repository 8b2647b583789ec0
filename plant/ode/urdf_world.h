#pragma once
// A URDF robot as ODE rigid bodies and joints, built from control/rbd's Model (the one URDF
// reader: same checks, same locked joints, same merged bodies): one free-floating root (or a
// root fixed to the world), one hinge or slider per rbd joint, links merged as rbd merges them
// (fixed joints, and joints the loader locked). The humanoid plant adds contacts and joint servos
// on top of this; control/rbd uses it as an independent dynamics oracle.
//
// Conventions (those of URDF):
//   - joint order: rbd's (joint i moves rbd body i + 1): movable joints in depth-first pre-order
//     of the tree, siblings in the order urdfdom lists them (alphabetical by joint name);
//   - link order: rbd's frames, every link in the same traversal (0 = root);
//   - q = 0 is the URDF zero pose; q > 0 turns (slides) the child about (along) +axis, the
//     axis being given in the joint frame; tau > 0 pushes q positive;
//   - continuous joints read back wrapped to (-pi, pi];
//   - every pose and velocity is in world coordinates; velocities are those of the link frame
//     origin, not of its centre of mass.
//
// ODE needs each body's centre of mass at the body position, so a body sits at the COM of its
// rbd body (the link plus the links fixed to it) with the axes of that body's link frame;
// link frames are converted to and from it. The RT-path members (step, set_joint_torques, the
// Ref-taking readers, link_state, base_state, set_state) do not allocate.
#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "control/rbd/model.h"
#include "control/rbd/urdf_loader.h"
#include "plant/ode/urdf_collisions.h"

namespace moth::plant::ode {

// dInitODE2 once per process (thread-safe) and ODE's per-thread data for the calling thread;
// every constructor here calls it, and so must code that makes ODE objects of its own first.
void ensure_ode_initialized();

struct UrdfWorldOptions {
  double gravity_mps2 = 9.81;        // along -z of the world
  bool fixed_base = false;           // weld the root body to the world at its set_state pose
  bool enable_joint_limits = false;  // URDF <limit> lower/upper as ODE stops (not continuous)
  control::rbd::UrdfOptions urdf{};  // how the reader treats massless and mimic joints
};

class UrdfWorld {
 public:
  // Loads the URDF (control::rbd::load_urdf_file with options.urdf) and builds the world at the
  // zero pose, root frame at the world origin. Throws std::runtime_error naming the file and
  // the URDF element on bad input: the reader's UrdfError, a mesh collision, or a body that ODE
  // cannot integrate (no mass, or a rotational inertia about its centre of mass that is not
  // positive definite, e.g. a lone point mass: rbd accepts it, ODE's inverse inertia does not).
  UrdfWorld(const std::string& urdf_path, const UrdfWorldOptions& options);
  // The same robot built into a world that someone else owns (the humanoid plant puts several
  // robots and an object in one world and steps it itself): its bodies and joints go into
  // `shared_world`, its geoms into a new simple space inside `parent_space` (nullptr: a
  // top-level space). options.gravity_mps2 is not applied (the world's owner sets gravity).
  // The destructor then removes only this robot's joints, bodies and space; the world must
  // outlive it. Joints others attached to its bodies are left attached to nothing.
  UrdfWorld(const std::string& urdf_path, const UrdfWorldOptions& options, dWorldID shared_world,
            dSpaceID parent_space);
  ~UrdfWorld();
  UrdfWorld(const UrdfWorld&) = delete;
  UrdfWorld& operator=(const UrdfWorld&) = delete;

  std::size_t joint_count() const { return joints_.size(); }
  const std::string& joint_name(std::size_t i) const;
  int joint_index(std::string_view name) const;  // -1 if none
  std::size_t link_count() const { return model_.frames.size(); }
  const std::string& link_name(std::size_t i) const { return model_.frames[i].name; }
  int link_index(std::string_view name) const;  // -1 if none
  // The rbd model it was built from: limits, inertias, structure, locked joints.
  const control::rbd::Model& model() const { return model_; }

  // Base = URDF root link: pose of the root link frame (not its COM) in world, linear velocity
  // of its origin and angular velocity, both in world coordinates. Sets every body's pose and
  // velocity consistently by forward kinematics through the tree. With fixed_base the root is
  // re-welded where it is put (give it zero velocity: the weld removes any at the next step).
  void set_state(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& quat_WB,
                 const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_W,
                 const Eigen::VectorXd& q_joints, const Eigen::VectorXd& qd_joints);
  // Joint torques (N m) or forces (N), applied at every following step until changed.
  void set_joint_torques(const Eigen::VectorXd& tau);
  // Adds the joint torques to the ODE joints for the next world step (ODE clears added forces
  // after each step). step() does this itself; a shared world's owner calls it before it steps.
  void apply_joint_torques();
  void step(double dt_s);  // apply_joint_torques, then dWorldStep of the whole world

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
    Eigen::Vector3d com_G{Eigen::Vector3d::Zero()};  // COM in the rbd body frame
    double mass_kg{0.0};
  };
  struct Joint {
    dJointID id{nullptr};
    bool prismatic{false};
  };

  void check_bodies() const;
  void build(const std::string& urdf_path, dWorldID shared_world, dSpaceID parent_space);
  void build_joints_and_geoms(const std::vector<UrdfCollision>& collisions);
  void apply_forward_kinematics(const Eigen::Isometry3d& T_WB, const Eigen::Vector3d& v_WB_W,
                                const Eigen::Vector3d& w_WB_W, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd);

  control::rbd::Model model_;
  UrdfWorldOptions options_;
  dWorldID world_{nullptr};
  bool owns_world_{true};
  dSpaceID space_{nullptr};
  dJointID base_weld_{nullptr};
  std::vector<Body> bodies_;   // per rbd body
  std::vector<Joint> joints_;  // per rbd joint
  Eigen::VectorXd tau_;
  double total_mass_kg_{0.0};
  // set_state scratch, sized at construction: each body frame's pose and origin velocity in
  // world.
  std::vector<Eigen::Isometry3d> T_WB_;
  std::vector<Eigen::Vector3d> v_WB_W_;
  std::vector<Eigen::Vector3d> w_WB_W_;
};

}  // namespace moth::plant::ode
