#pragma once
// The ODE world of the push/pull scenarios (thesis §3.3, §4.2-4.3): a flat floor, a box-shaped
// massive object, one or two humanoids (UrdfWorld, the rbd model's bodies and joint order) with
// joint servos (eq. 4.13), hands welded to the object's handles, and Coulomb friction
// mu_s / mu_k on every floor contact (friction.h). It stands in for OpenHRP: the motion
// generators send phi_ref per robot and read back what a robot's sensors and a motion-capture
// system would give (joints, wrist and foot F/T, sole and object poses).
//
// Sensor conventions (those of the thesis' plots):
//   - wrist F/T: the force and moment the object exerts on the hand through the weld (pushing
//     the object along +x reads a negative x force, §3.3.2), about the hand point (the hand
//     frame's origin), in the hand frame's axes; wrist_W the same in world axes;
//   - foot F/T: the force and moment the floor exerts on the foot, summed over the foot's
//     contacts, about the sole frame's origin, in the sole frame's axes (f_z > 0 when standing,
//     so Cond = mu f_z - |f_xy| of eq. 4.18 is read directly); foot_W the same in world axes.
//
// Only floor contacts are simulated (feet and any other robot geom against the floor, the
// object against the floor); robot-object and robot-robot contacts are not: the hands are
// welded, and the scenarios keep the rest apart.
//
// configure (constructor) allocates everything; step() does not allocate in moth's code (ODE's
// own allocations in collision and stepping are measured by tests/plant/ode and described in
// plant/ode/README.md).
#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "plant/ode/friction.h"
#include "plant/ode/joint_servo.h"
#include "plant/ode/push_pull_model.h"
#include "plant/ode/urdf_world.h"

namespace moth::plant::ode {

struct Wrench {
  Eigen::Vector3d force_N{Eigen::Vector3d::Zero()};
  Eigen::Vector3d moment_Nm{Eigen::Vector3d::Zero()};
};

struct Pose {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond quat_W{Eigen::Quaterniond::Identity()};
};

struct FootData {
  Wrench wrench_sole;  // floor on foot, about the sole origin, sole axes
  Wrench wrench_W;     // the same about the sole origin, world axes
  Pose sole;           // sole frame in world
  int contacts = 0;
  int sliding_contacts = 0;  // contacts that used mu_kinetic this step
};

struct GraspData {
  bool welded = false;
  double hand_to_handle_at_weld_m = 0.0;  // distance hand point - handle when welded
  Wrench wrench_hand;                     // object on hand, about the hand point, hand axes
  Wrench wrench_W;                        // the same about the hand point, world axes
  Pose hand;
};

struct RobotData {
  Eigen::VectorXd q_rad, qdot_radps, tau_Nm, phi_ref_rad;  // joint order of the rbd model
  Pose base;
  Eigen::Vector3d v_base_W{Eigen::Vector3d::Zero()}, w_base_W{Eigen::Vector3d::Zero()};
  FootData left_foot, right_foot;
  std::vector<GraspData> grasps;  // in RobotPlacementModel::grasps order
  int other_floor_contacts = 0;   // robot geoms other than the feet touching the floor
};

struct ObjectData {
  Pose pose;
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()}, w_W{Eigen::Vector3d::Zero()};
  double tilt_rad = 0.0;  // angle between the object's z axis and the world's
  Wrench floor_W;         // floor on object, summed, about the object centre, world axes
  int contacts = 0;
  int sliding_contacts = 0;
};

class PushPullWorld {
 public:
  // Throws std::invalid_argument / std::runtime_error naming the robot, frame or handle on bad
  // input (unknown hand frame or handle, a pose whose soles cannot both be flat, ...).
  explicit PushPullWorld(const PushPullWorldModel& model);
  ~PushPullWorld();
  PushPullWorld(const PushPullWorld&) = delete;
  PushPullWorld& operator=(const PushPullWorld&) = delete;

  const PushPullWorldModel& model() const { return model_; }
  std::size_t robot_count() const { return robots_.size(); }
  const UrdfWorld& robot(std::size_t r) const { return *robots_[r].world; }
  const JointServo& servo(std::size_t r) const { return robots_[r].servo; }
  const control::rbd::Model& rbd_model(std::size_t r) const { return robots_[r].world->model(); }

  // The servo reference of robot r (size: its joint count), held until changed. Initially q0.
  void set_joint_reference(std::size_t r, const Eigen::Ref<const Eigen::VectorXd>& phi_ref_rad);
  // An external force on the object (world axes) at a point of it (object frame), applied at
  // every step until changed: the "known push" of the tests and benchmarks.
  void set_object_external_force(const Eigen::Vector3d& force_W_N,
                                 const Eigen::Vector3d& point_O_m);

  // One step of dt_s: servo torques from the state at the start of the step, welds due by
  // then, floor contacts with their friction, the ODE step, then the sensor readings.
  void step(double dt_s);

  double time_s() const { return time_s_; }
  const RobotData& robot_data(std::size_t r) const { return robots_[r].data; }
  const ObjectData& object_data() const { return object_data_; }
  // Sum of the masses of the robots and the object times g.
  double total_weight_N() const;

  dWorldID world() const { return world_; }
  dBodyID object_body() const { return object_body_; }

 private:
  // What a floor contact pair belongs to; `owner` is a robot index or -1 for the object.
  enum class Part : std::uint8_t { kObject, kLeftFoot, kRightFoot, kOther };
  struct Pair {
    dGeomID geom{nullptr};
    dBodyID body{nullptr};
    int owner{-1};
    Part part{Part::kOther};
    Eigen::Vector3d last_tangential_force_W{Eigen::Vector3d::Zero()};
  };
  struct ContactRecord {
    int pair{0};
    bool sliding{false};
  };
  struct Grasp {
    int hand_link{0};
    dBodyID hand_body{nullptr};
    Eigen::Vector3d handle_O{Eigen::Vector3d::Zero()};
    double weld_time_s{0.0};
    dJointID joint{nullptr};
    dJointFeedback feedback{};
  };
  struct Robot {
    std::unique_ptr<UrdfWorld> world;
    JointServo servo;
    int left_sole{0}, right_sole{0};
    dBodyID left_foot_body{nullptr}, right_foot_body{nullptr};
    std::vector<Grasp> grasps;
    RobotData data;
  };

  void build_object();
  void build_robot(const RobotPlacementModel& placement);
  void build();             // the constructor's work, undone by release() if it throws
  void release() noexcept;  // every ODE object, in dependency order (destructor)
  void configure_stepper();
  void weld_due_grasps();
  void make_contacts();
  void read_sensors();

  PushPullWorldModel model_;
  dWorldID world_{nullptr};
  dSpaceID space_{nullptr};
  dGeomID floor_{nullptr};
  dBodyID object_body_{nullptr};
  dGeomID object_geom_{nullptr};
  dJointGroupID contact_group_{nullptr};
  std::vector<Robot> robots_;
  std::vector<Pair> pairs_;
  std::vector<dContact> contact_scratch_;         // max_contacts_per_pair
  std::vector<dJointFeedback> contact_feedback_;  // one per possible contact
  std::vector<ContactRecord> contact_records_;
  std::size_t contact_count_{0};
  Eigen::Vector3d object_force_W_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d object_force_point_O_{Eigen::Vector3d::Zero()};
  ObjectData object_data_;
  double time_s_{0.0};
};

}  // namespace moth::plant::ode
