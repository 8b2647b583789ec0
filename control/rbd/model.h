#pragma once
// The kinematic tree of a floating-base robot: immutable after configure (see README.md for the
// conventions of q and v).
//
// Bodies are numbered in depth-first pre-order of the URDF tree, so parent[i] < i and the
// subtree of body i is the contiguous range [i, subtree_end[i]). Body 0 is the floating base
// (the URDF root link, with every link fixed to it); body i >= 1 is moved by the 1-DOF joint
// i - 1, whose coordinate is q[7 + i - 1] and whose rate is v[6 + i - 1].
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "control/rbd/spatial.h"

namespace moth::control::rbd {

// Result of an RT-path routine that can fail (a factorization meeting a matrix that is not
// positive definite, i.e. non-finite input).
enum class Status : std::uint8_t { kOk, kNotPositiveDefinite };

enum class JointType : std::uint8_t {
  kFreeFlyer,   // body 0 only: 7 coordinates, 6 rates
  kRevolute,    // 1 rate about the joint axis, position limits
  kContinuous,  // revolute without position limits
  kPrismatic,   // 1 rate along the joint axis
};

const char* joint_type_name(JointType type);

// URDF <limit>; absent bounds are -inf / +inf.
struct JointLimits {
  double lower{-std::numeric_limits<double>::infinity()};    // rad or m
  double upper{std::numeric_limits<double>::infinity()};     // rad or m
  double velocity{std::numeric_limits<double>::infinity()};  // rad/s or m/s
  double effort{std::numeric_limits<double>::infinity()};    // N m or N
};

// A named frame: one per URDF link. Links moved by a joint are frames at their body's origin;
// links attached by fixed joints keep their placement in the body they were merged into.
struct Frame {
  std::string name;            // URDF link name
  int body{0};                 // body the frame is attached to
  Transform placement;         // X_body,frame
  bool at_body_origin{false};  // placement is the identity (the link that defines the body)
};

// A mass welded to a named frame (thesis §4.2.2): it has inertia but no weight (gravity acts on
// the real links only), so it enters H*, c* and J* but not g.
struct VirtualMass {
  int frame{-1};
  double mass_kg{0.0};
  Matrix3 rotational_inertia{Matrix3::Zero()};  // about the frame origin, frame axes [kg m^2]
};

// A movable URDF joint that the loader made rigid (urdf_loader.h, UrdfOptions): the model has
// no coordinate for it, its child link is a frame on the parent body, held at `position`.
enum class LockReason : std::uint8_t {
  kMimic,     // <mimic>: held at offset + multiplier x the master's reference position 0
  kMassless,  // a massless leaf chain (nothing with mass moves with the joint): held at 0
};

struct LockedJoint {
  std::string name;
  JointType type{JointType::kRevolute};  // as declared in the URDF
  double position{0.0};                  // rad or m, where it is held
  LockReason reason{LockReason::kMimic};
  std::string master;      // kMimic: the joint it mimics
  double multiplier{1.0};  // kMimic: q = multiplier q_master + offset
  double offset{0.0};      // kMimic, rad or m
};

struct Model {
  std::string name;    // URDF robot name
  std::string source;  // where it was loaded from, for messages

  int nq{7};       // 7 + number of movable joints
  int nv{6};       // 6 + number of movable joints
  int nbodies{1};  // 1 + number of movable joints
  int njoints{0};  // movable joints

  // Per body (size nbodies). Body 0: parent -1, kFreeFlyer, identity placement.
  std::vector<int> parent;                    // parent body; -1: the floating base
  std::vector<int> subtree_end;               // one past the last body of the subtree
  std::vector<JointType> joint_type;          // the joint that moves the body
  std::vector<Transform> joint_placement;     // X_parent,body at q = 0 (URDF joint <origin>)
  std::vector<Vector3> joint_axis;            // unit, in the body (= joint) frame
  std::vector<Vector6> motion_subspace;       // S: [0; axis] revolute, [axis; 0] prismatic
  std::vector<Inertia> inertia;               // real links merged into the body, body frame
  std::vector<Inertia> inertia_with_virtual;  // inertia plus the virtual masses on the body
  std::vector<int> body_link_frame;           // frame of the link that defines the body

  // Per movable joint j (size njoints): the joint of body j + 1.
  std::vector<std::string> joint_name;
  std::vector<JointLimits> limits;

  std::vector<Frame> frames;  // one per URDF link, in the same depth-first order (0 = root)
  std::vector<VirtualMass> virtual_masses;

  // What the loader changed from the URDF: joints it locked, bodies it gave a regularising
  // inertia (massless_joints: regularize; their mass is in mass_kg), and its warnings.
  std::vector<LockedJoint> locked_joints;
  std::vector<int> regularized_bodies;
  double regularization_mass_kg{0.0};  // total mass added by the regularisation
  std::vector<std::string> warnings;

  Vector3 gravity_W{0.0, 0.0, -9.81};  // [m/s^2]
  double mass_kg{0.0};                 // real links only (regularisation included)

  [[nodiscard]] int idx_q(int body) const { return 6 + body; }  // body >= 1
  [[nodiscard]] int idx_v(int body) const { return 5 + body; }  // body >= 1
};

// Name look-ups for configure time (they compare strings). -1 when absent.
[[nodiscard]] int frame_index(const Model& model, std::string_view name);
[[nodiscard]] int joint_index(const Model& model, std::string_view name);
// As frame_index, but throws std::invalid_argument naming the frame and the model.
[[nodiscard]] int require_frame(const Model& model, std::string_view name);

// Welds a virtual mass to a frame; returns its index in model.virtual_masses. Throws
// std::invalid_argument on an unknown frame or a mass that is not positive. Configure time.
int add_virtual_mass(Model& model, std::string_view frame_name, double mass_kg,
                     const Matrix3& rotational_inertia = Matrix3::Zero());
void clear_virtual_masses(Model& model);

}  // namespace moth::control::rbd
