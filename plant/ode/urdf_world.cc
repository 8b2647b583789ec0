#include "plant/ode/urdf_world.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace moth::plant::ode {
namespace {

Eigen::Vector3d to_eigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Quaterniond body_quaternion(dBodyID body) {
  const dReal* q = dBodyGetQuaternion(body);  // w x y z
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

Eigen::Isometry3d to_isometry(const control::rbd::Transform& X) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = X.R;
  T.translation() = X.p;
  return T;
}

void to_ode_rotation(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[4 * r + c] = R(r, c);
    out[4 * r + 3] = 0.0;
  }
}

}  // namespace

// dCloseODE is never called: worlds may outlive any single owner.
void ensure_ode_initialized() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

UrdfWorld::UrdfWorld(const std::string& urdf_path, const UrdfWorldOptions& options)
    : model_(control::rbd::load_urdf_file(urdf_path, options.urdf)), options_(options) {
  build(urdf_path, nullptr, nullptr);
}

UrdfWorld::UrdfWorld(const std::string& urdf_path, const UrdfWorldOptions& options,
                     dWorldID shared_world, dSpaceID parent_space)
    : model_(control::rbd::load_urdf_file(urdf_path, options.urdf)),
      options_(options),
      owns_world_(false) {
  if (shared_world == nullptr) {
    throw std::invalid_argument(model_.source + ": UrdfWorld: shared world is null");
  }
  build(urdf_path, shared_world, parent_space);
}

void UrdfWorld::build(const std::string& urdf_path, dWorldID shared_world, dSpaceID parent_space) {
  const std::vector<UrdfCollision> collisions = load_urdf_collisions(urdf_path);
  bodies_.resize(static_cast<std::size_t>(model_.nbodies));
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const control::rbd::Inertia& I = model_.inertia[b];
    bodies_[b].mass_kg = I.mass;
    if (I.mass > 0.0) bodies_[b].com_G = I.com();
    total_mass_kg_ += I.mass;
  }
  check_bodies();  // before any ODE object exists
  const std::size_t n_bodies = bodies_.size();
  T_WB_.assign(n_bodies, Eigen::Isometry3d::Identity());
  v_WB_W_.assign(n_bodies, Eigen::Vector3d::Zero());
  w_WB_W_.assign(n_bodies, Eigen::Vector3d::Zero());
  tau_ = Eigen::VectorXd::Zero(model_.njoints);

  ensure_ode_initialized();
  if (owns_world_) {
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0.0, 0.0, -options_.gravity_mps2);
  } else {
    world_ = shared_world;
  }
  space_ = dSimpleSpaceCreate(parent_space);
  for (Body& body : bodies_) body.id = dBodyCreate(world_);
  build_joints_and_geoms(collisions);
}

UrdfWorld::~UrdfWorld() {
  if (space_ != nullptr) dSpaceDestroy(space_);  // destroys its geoms
  if (owns_world_) {
    if (world_ != nullptr) dWorldDestroy(world_);  // destroys bodies and joints
    return;
  }
  for (const Joint& joint : joints_) dJointDestroy(joint.id);
  if (base_weld_ != nullptr) dJointDestroy(base_weld_);
  for (const Body& body : bodies_) dBodyDestroy(body.id);
}

// ODE integrates each body with the inverse of its rotational inertia, so every body needs a
// mass and a positive definite inertia about its centre of mass. rbd accepts bodies that have
// neither as long as the mass matrix stays regular (a massless link between two joints, a point
// mass off the joint axis); ODE cannot simulate them.
void UrdfWorld::check_bodies() const {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const control::rbd::Inertia& I = model_.inertia[b];
    const std::string& link =
        model_.frames[static_cast<std::size_t>(model_.body_link_frame[b])].name;
    const std::string where =
        model_.source + ": link '" + link + "'" +
        (b == 0 ? " (the root)" : " (moved by joint '" + model_.joint_name[b - 1] + "')");
    if (!(I.mass > 0.0)) {
      throw std::runtime_error(where +
                               ": no mass on it or on the links fixed to it; the ODE world needs "
                               "mass on every moving body");
    }
    const Eigen::Matrix3d I_C = I.inertia_about_com();
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_C).eigenvalues()(0);
    // 1e-9 of the trace: far below a real body's smallest moment, above the rounding of
    // shifting a point mass's inertia to its centre of mass.
    if (!(smallest > 1e-9 * I_C.trace())) {
      std::ostringstream os;
      os << where << ": its rotational inertia about its centre of mass is singular (smallest "
         << "principal moment " << smallest << " kg m^2, e.g. a lone point mass); the ODE world "
         << "needs a positive definite one on every body";
      throw std::runtime_error(os.str());
    }
  }
}

void UrdfWorld::build_joints_and_geoms(const std::vector<UrdfCollision>& collisions) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Eigen::Matrix3d I = model_.inertia[b].inertia_about_com();
    dMass mass;
    dMassSetParameters(&mass, bodies_[b].mass_kg, 0.0, 0.0, 0.0, I(0, 0), I(1, 1), I(2, 2), I(0, 1),
                       I(0, 2), I(1, 2));
    dBodySetMass(bodies_[b].id, &mass);
  }

  // ODE takes a hinge's zero angle (a slider's zero position) from the bodies' poses when the
  // axis is set, so the joints are made with the bodies at the URDF zero pose.
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(tau_.size());
  apply_forward_kinematics(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), zeros, zeros);
  joints_.reserve(static_cast<std::size_t>(model_.njoints));
  for (std::size_t b = 1; b < bodies_.size(); ++b) {
    // body1 = child, body2 = parent: ODE measures body1 relative to body2 about +axis, which
    // is URDF's sign for q, and dJointAddHingeTorque pushes body1 positively.
    dBodyID child = bodies_[b].id;
    dBodyID parent = bodies_[static_cast<std::size_t>(model_.parent[b])].id;
    const Eigen::Vector3d anchor = T_WB_[b].translation();
    const Eigen::Vector3d axis = T_WB_[b].linear() * model_.joint_axis[b];
    const control::rbd::JointType type = model_.joint_type[b];
    Joint joint{.prismatic = type == control::rbd::JointType::kPrismatic};
    if (joint.prismatic) {
      joint.id = dJointCreateSlider(world_, nullptr);
      dJointAttach(joint.id, child, parent);
      dJointSetSliderAxis(joint.id, axis.x(), axis.y(), axis.z());
    } else {
      joint.id = dJointCreateHinge(world_, nullptr);
      dJointAttach(joint.id, child, parent);
      dJointSetHingeAnchor(joint.id, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(joint.id, axis.x(), axis.y(), axis.z());
    }
    const control::rbd::JointLimits& limits = model_.limits[b - 1];
    if (options_.enable_joint_limits && type != control::rbd::JointType::kContinuous) {
      double lo = limits.lower;
      double hi = limits.upper;
      if (!joint.prismatic) {  // ODE hinge stops work within [-pi, pi]
        lo = std::max(lo, -std::numbers::pi);
        hi = std::min(hi, std::numbers::pi);
      }
      if (joint.prismatic) {
        dJointSetSliderParam(joint.id, dParamLoStop, lo);
        dJointSetSliderParam(joint.id, dParamHiStop, hi);
      } else {
        dJointSetHingeParam(joint.id, dParamLoStop, lo);
        dJointSetHingeParam(joint.id, dParamHiStop, hi);
      }
    }
    joints_.push_back(joint);
  }

  for (const UrdfCollision& c : collisions) {
    const int frame = control::rbd::frame_index(model_, c.link);
    if (frame < 0) continue;  // not reachable: the reader keeps every link as a frame
    const control::rbd::Frame& f = model_.frames[static_cast<std::size_t>(frame)];
    const Body& body = bodies_[static_cast<std::size_t>(f.body)];
    dGeomID geom = nullptr;
    switch (c.shape) {
      case UrdfCollision::Shape::kBox:
        geom = dCreateBox(space_, c.size_m.x(), c.size_m.y(), c.size_m.z());
        break;
      case UrdfCollision::Shape::kSphere:
        geom = dCreateSphere(space_, c.size_m.x());
        break;
      case UrdfCollision::Shape::kCylinder:  // both along z
        geom = dCreateCylinder(space_, c.size_m.x(), c.size_m.y());
        break;
    }
    dGeomSetBody(geom, body.id);
    // ODE body frame: at the body's COM with the rbd body's axes.
    const Eigen::Isometry3d T_bC =
        Eigen::Translation3d(-body.com_G) * to_isometry(f.placement) * c.T_LC;
    dGeomSetOffsetPosition(geom, T_bC.translation().x(), T_bC.translation().y(),
                           T_bC.translation().z());
    dMatrix3 R;
    to_ode_rotation(T_bC.linear(), R);
    dGeomSetOffsetRotation(geom, R);
  }

  if (options_.fixed_base) {
    base_weld_ = dJointCreateFixed(world_, nullptr);
    dJointAttach(base_weld_, bodies_[0].id, nullptr);
    dJointSetFixed(base_weld_);
  }
}

// Poses and origin velocities of the rbd body frames through the tree, then the ODE bodies
// (at the COM) from them.
void UrdfWorld::apply_forward_kinematics(const Eigen::Isometry3d& T_WB,
                                         const Eigen::Vector3d& v_WB_W,
                                         const Eigen::Vector3d& w_WB_W, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd) {
  T_WB_[0] = T_WB;
  v_WB_W_[0] = v_WB_W;
  w_WB_W_[0] = w_WB_W;
  for (std::size_t b = 1; b < bodies_.size(); ++b) {
    const std::size_t p = static_cast<std::size_t>(model_.parent[b]);
    const control::rbd::Transform& X_PJ = model_.joint_placement[b];
    const Eigen::Vector3d& axis_J = model_.joint_axis[b];
    Eigen::Isometry3d T_WJ = T_WB_[p];  // joint frame at q = 0
    T_WJ.translation() += T_WB_[p].linear() * X_PJ.p;
    T_WJ.linear() = T_WB_[p].linear() * X_PJ.R;
    const Eigen::Vector3d axis_W = T_WJ.linear() * axis_J;
    const Eigen::Index j = static_cast<Eigen::Index>(b - 1);
    T_WB_[b] = T_WJ;
    w_WB_W_[b] = w_WB_W_[p];
    if (model_.joint_type[b] == control::rbd::JointType::kPrismatic) {
      T_WB_[b].translation() += axis_W * q(j);
    } else {
      T_WB_[b].linear() = T_WJ.linear() * Eigen::AngleAxisd(q(j), axis_J).toRotationMatrix();
      w_WB_W_[b] += axis_W * qd(j);
    }
    v_WB_W_[b] = v_WB_W_[p] + w_WB_W_[p].cross(T_WB_[b].translation() - T_WB_[p].translation());
    if (model_.joint_type[b] == control::rbd::JointType::kPrismatic) v_WB_W_[b] += axis_W * qd(j);
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    const Eigen::Matrix3d& R_WG = T_WB_[b].linear();
    const Eigen::Vector3d r_W = R_WG * body.com_G;
    const Eigen::Vector3d p = T_WB_[b].translation() + r_W;
    const Eigen::Vector3d v = v_WB_W_[b] + w_WB_W_[b].cross(r_W);
    const Eigen::Quaterniond quat(R_WG);
    const dQuaternion ode_quat = {quat.w(), quat.x(), quat.y(), quat.z()};
    dBodySetPosition(body.id, p.x(), p.y(), p.z());
    dBodySetQuaternion(body.id, ode_quat);
    dBodySetLinearVel(body.id, v.x(), v.y(), v.z());
    dBodySetAngularVel(body.id, w_WB_W_[b].x(), w_WB_W_[b].y(), w_WB_W_[b].z());
  }
}

void UrdfWorld::set_state(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& quat_WB,
                          const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_W,
                          const Eigen::VectorXd& q_joints, const Eigen::VectorXd& qd_joints) {
  if (q_joints.size() != tau_.size() || qd_joints.size() != tau_.size()) {
    throw std::invalid_argument(model_.source + ": set_state: expected " +
                                std::to_string(tau_.size()) + " joint positions and velocities");
  }
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  T_WB.linear() = quat_WB.normalized().toRotationMatrix();
  T_WB.translation() = p_WB;
  apply_forward_kinematics(T_WB, v_WB_W, w_WB_W, q_joints, qd_joints);
  if (base_weld_ != nullptr) dJointSetFixed(base_weld_);
}

void UrdfWorld::set_joint_torques(const Eigen::VectorXd& tau) {
  // Precondition: joint_count() entries. Copied into the pre-sized vector, never resized, so
  // a wrong size (a bug, caught by the assert in debug builds) cannot allocate or overrun.
  assert(tau.size() == tau_.size());
  const Eigen::Index n = std::min(tau.size(), tau_.size());
  tau_.head(n) = tau.head(n);
}

void UrdfWorld::apply_joint_torques() {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const double tau = tau_(static_cast<Eigen::Index>(i));
    if (joints_[i].prismatic) {
      dJointAddSliderForce(joints_[i].id, tau);
    } else {
      dJointAddHingeTorque(joints_[i].id, tau);
    }
  }
}

void UrdfWorld::step(double dt_s) {
  apply_joint_torques();
  dWorldStep(world_, dt_s);
}

void UrdfWorld::joint_positions(Eigen::Ref<Eigen::VectorXd> q) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    q(static_cast<Eigen::Index>(i)) = joints_[i].prismatic ? dJointGetSliderPosition(joints_[i].id)
                                                           : dJointGetHingeAngle(joints_[i].id);
  }
}

void UrdfWorld::joint_velocities(Eigen::Ref<Eigen::VectorXd> qd) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const dJointID id = joints_[i].id;
    if (!joints_[i].prismatic) {
      qd(static_cast<Eigen::Index>(i)) = dJointGetHingeAngleRate(id);  // axis . (w1 - w2)
      continue;
    }
    // dJointGetSliderPositionRate is axis . (v1 - v2), which counts the parent's rotation
    // carrying the child's COM sideways; the slide rate is the child's velocity relative to
    // the parent's frame: axis . (v1 - v2 - w2 x (p1 - p2)).
    dBodyID child = dJointGetBody(id, 0);
    dBodyID parent = dJointGetBody(id, 1);
    dVector3 axis;
    dJointGetSliderAxis(id, axis);
    const Eigen::Vector3d r =
        to_eigen(dBodyGetPosition(child)) - to_eigen(dBodyGetPosition(parent));
    const Eigen::Vector3d v_rel = to_eigen(dBodyGetLinearVel(child)) -
                                  to_eigen(dBodyGetLinearVel(parent)) -
                                  to_eigen(dBodyGetAngularVel(parent)).cross(r);
    qd(static_cast<Eigen::Index>(i)) = to_eigen(axis).dot(v_rel);
  }
}

Eigen::VectorXd UrdfWorld::joint_positions() const {
  Eigen::VectorXd q(tau_.size());
  joint_positions(q);
  return q;
}

Eigen::VectorXd UrdfWorld::joint_velocities() const {
  Eigen::VectorXd qd(tau_.size());
  joint_velocities(qd);
  return qd;
}

void UrdfWorld::link_state(std::size_t link_index, Eigen::Vector3d& p_WL,
                           Eigen::Quaterniond& quat_WL, Eigen::Vector3d& v_WL_W,
                           Eigen::Vector3d& w_WL_W) const {
  const control::rbd::Frame& frame = model_.frames[link_index];
  const Body& body = bodies_[static_cast<std::size_t>(frame.body)];
  const Eigen::Quaterniond quat_WG = body_quaternion(body.id);
  const Eigen::Vector3d p_Wb = to_eigen(dBodyGetPosition(body.id));
  p_WL = p_Wb + quat_WG * (frame.placement.p - body.com_G);
  quat_WL = quat_WG * Eigen::Quaterniond(frame.placement.R);
  w_WL_W = to_eigen(dBodyGetAngularVel(body.id));
  v_WL_W = to_eigen(dBodyGetLinearVel(body.id)) + w_WL_W.cross(p_WL - p_Wb);
}

void UrdfWorld::base_state(Eigen::Vector3d& p_WB, Eigen::Quaterniond& quat_WB,
                           Eigen::Vector3d& v_WB_W, Eigen::Vector3d& w_WB_W) const {
  link_state(0, p_WB, quat_WB, v_WB_W, w_WB_W);
}

void UrdfWorld::center_of_mass(Eigen::Vector3d& p_WC, Eigen::Vector3d& v_WC_W) const {
  p_WC.setZero();
  v_WC_W.setZero();
  for (const Body& body : bodies_) {
    p_WC += body.mass_kg * to_eigen(dBodyGetPosition(body.id));
    v_WC_W += body.mass_kg * to_eigen(dBodyGetLinearVel(body.id));
  }
  p_WC /= total_mass_kg_;
  v_WC_W /= total_mass_kg_;
}

void UrdfWorld::momentum(Eigen::Vector3d& linear_W, Eigen::Vector3d& angular_W) const {
  linear_W.setZero();
  angular_W.setZero();
  for (const Body& body : bodies_) {
    dMass mass;
    dBodyGetMass(body.id, &mass);
    Eigen::Matrix3d I_b;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) I_b(r, c) = mass.I[4 * r + c];
    }
    const Eigen::Matrix3d R = body_quaternion(body.id).toRotationMatrix();
    const Eigen::Vector3d p = to_eigen(dBodyGetPosition(body.id));
    const Eigen::Vector3d h = body.mass_kg * to_eigen(dBodyGetLinearVel(body.id));
    linear_W += h;
    angular_W += p.cross(h) + R * I_b * R.transpose() * to_eigen(dBodyGetAngularVel(body.id));
  }
}

const std::string& UrdfWorld::joint_name(std::size_t i) const { return model_.joint_name[i]; }

int UrdfWorld::joint_index(std::string_view name) const {
  return control::rbd::joint_index(model_, name);
}

int UrdfWorld::link_index(std::string_view name) const {
  return control::rbd::frame_index(model_, name);
}

dBodyID UrdfWorld::body(std::size_t link_index) const {
  return bodies_[static_cast<std::size_t>(model_.frames[link_index].body)].id;
}

}  // namespace moth::plant::ode
