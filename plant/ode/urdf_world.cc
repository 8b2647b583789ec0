#include "plant/ode/urdf_world.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace moth::plant::ode {
namespace {

// dInitODE2 once per process (thread-safe), and ODE's per-thread data for each thread that
// builds a world. dCloseODE is never called: worlds may outlive any single owner.
void ensure_ode_initialized() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

Eigen::Vector3d to_eigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Quaterniond body_quaternion(dBodyID body) {
  const dReal* q = dBodyGetQuaternion(body);  // w x y z
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

bool is_group_start(const UrdfLink& link) { return link.joint_type != UrdfJointType::kFixed; }

std::string group_description(const UrdfLink& link) {
  if (link.parent < 0) return "link '" + link.name + "' (the root)";
  return "link '" + link.name + "' (moved by joint '" + link.joint_name + "')";
}

void to_ode_rotation(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[4 * r + c] = R(r, c);
    out[4 * r + 3] = 0.0;
  }
}

}  // namespace

UrdfWorld::UrdfWorld(const std::string& urdf_path, const UrdfWorldOptions& options)
    : tree_(load_urdf_tree(urdf_path)), options_(options) {
  build_bodies();  // validates before any ODE object exists
  const std::size_t n_links = tree_.links.size();
  T_WL_.assign(n_links, Eigen::Isometry3d::Identity());
  v_WL_W_.assign(n_links, Eigen::Vector3d::Zero());
  w_WL_W_.assign(n_links, Eigen::Vector3d::Zero());
  tau_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree_.joint_links.size()));

  ensure_ode_initialized();
  world_ = dWorldCreate();
  space_ = dSimpleSpaceCreate(nullptr);
  dWorldSetGravity(world_, 0.0, 0.0, -options_.gravity_mps2);
  for (Body& body : bodies_) body.id = dBodyCreate(world_);
  build_joints_and_geoms();
}

UrdfWorld::~UrdfWorld() {
  if (space_ != nullptr) dSpaceDestroy(space_);  // destroys its geoms
  if (world_ != nullptr) dWorldDestroy(world_);  // destroys bodies and joints
}

// Groups links into bodies: a root or movable-joint child starts a group, fixed-joint children
// join their parent's. Mass, COM and inertia about the COM are merged in the group frame.
void UrdfWorld::build_bodies() {
  placement_.assign(tree_.links.size(), LinkPlacement{});
  std::vector<Eigen::Vector3d> first_moment;  // sum of m * COM, group frame
  for (std::size_t i = 0; i < tree_.links.size(); ++i) {
    const UrdfLink& link = tree_.links[i];
    LinkPlacement& place = placement_[i];
    if (is_group_start(link)) {
      place.body = static_cast<int>(bodies_.size());
      bodies_.push_back(Body{.group_link = static_cast<int>(i)});
      first_moment.emplace_back(Eigen::Vector3d::Zero());
    } else {
      const LinkPlacement& parent = placement_[static_cast<std::size_t>(link.parent)];
      place.body = parent.body;
      place.T_GL = parent.T_GL * link.T_PJ;
    }
    if (link.has_inertial) {
      Body& body = bodies_[static_cast<std::size_t>(place.body)];
      body.mass_kg += link.mass_kg;
      first_moment[static_cast<std::size_t>(place.body)] +=
          link.mass_kg * (place.T_GL * link.com_L);
    }
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    Body& body = bodies_[b];
    if (!(body.mass_kg > 0.0)) {
      throw std::runtime_error(
          tree_.source + ": " +
          group_description(tree_.links[static_cast<std::size_t>(body.group_link)]) +
          ": no <inertial> on it or on the links fixed to it; a moving link needs mass");
    }
    body.com_G = first_moment[b] / body.mass_kg;
    total_mass_kg_ += body.mass_kg;
  }
}

void UrdfWorld::build_joints_and_geoms() {
  // Inertia about each body's COM in its group axes (parallel-axis theorem over the group).
  std::vector<Eigen::Matrix3d> inertia(bodies_.size(), Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < tree_.links.size(); ++i) {
    const UrdfLink& link = tree_.links[i];
    if (!link.has_inertial) continue;
    const LinkPlacement& place = placement_[i];
    const Body& body = bodies_[static_cast<std::size_t>(place.body)];
    const Eigen::Matrix3d R_GL = place.T_GL.linear();
    const Eigen::Vector3d r = place.T_GL * link.com_L - body.com_G;
    inertia[static_cast<std::size_t>(place.body)] +=
        R_GL * link.inertia_com_L * R_GL.transpose() +
        link.mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Eigen::Matrix3d& I = inertia[b];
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
  joints_.reserve(tree_.joint_links.size());
  for (const int joint_link : tree_.joint_links) {
    const std::size_t li = static_cast<std::size_t>(joint_link);
    const UrdfLink& link = tree_.links[li];
    // body1 = child, body2 = parent: ODE measures body1 relative to body2 about +axis, which
    // is URDF's sign for q, and dJointAddHingeTorque pushes body1 positively.
    dBodyID child = bodies_[static_cast<std::size_t>(placement_[li].body)].id;
    dBodyID parent =
        bodies_[static_cast<std::size_t>(placement_[static_cast<std::size_t>(link.parent)].body)]
            .id;
    const Eigen::Vector3d anchor = T_WL_[li].translation();
    const Eigen::Vector3d axis = T_WL_[li].linear() * link.axis_J;
    Joint joint{.link = joint_link, .prismatic = link.joint_type == UrdfJointType::kPrismatic};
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
    if (options_.enable_joint_limits && link.joint_type != UrdfJointType::kContinuous) {
      double lo = link.lower;
      double hi = link.upper;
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

  for (std::size_t i = 0; i < tree_.links.size(); ++i) {
    const LinkPlacement& place = placement_[i];
    const Body& body = bodies_[static_cast<std::size_t>(place.body)];
    for (const UrdfCollision& c : tree_.links[i].collisions) {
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
      // Body frame: at the group COM with the group axes.
      const Eigen::Isometry3d T_bC = Eigen::Translation3d(-body.com_G) * place.T_GL * c.T_LC;
      dGeomSetOffsetPosition(geom, T_bC.translation().x(), T_bC.translation().y(),
                             T_bC.translation().z());
      dMatrix3 R;
      to_ode_rotation(T_bC.linear(), R);
      dGeomSetOffsetRotation(geom, R);
    }
  }

  if (options_.fixed_base) {
    base_weld_ = dJointCreateFixed(world_, nullptr);
    dJointAttach(base_weld_, bodies_[0].id, nullptr);
    dJointSetFixed(base_weld_);
  }
}

void UrdfWorld::apply_forward_kinematics(const Eigen::Isometry3d& T_WB,
                                         const Eigen::Vector3d& v_WB_W,
                                         const Eigen::Vector3d& w_WB_W, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd) {
  for (std::size_t i = 0; i < tree_.links.size(); ++i) {
    const UrdfLink& link = tree_.links[i];
    if (link.parent < 0) {
      T_WL_[i] = T_WB;
      v_WL_W_[i] = v_WB_W;
      w_WL_W_[i] = w_WB_W;
      continue;
    }
    const std::size_t p = static_cast<std::size_t>(link.parent);
    const Eigen::Isometry3d T_WJ = T_WL_[p] * link.T_PJ;  // joint frame at q = 0
    const Eigen::Vector3d axis_W = T_WJ.linear() * link.axis_J;
    T_WL_[i] = T_WJ;
    w_WL_W_[i] = w_WL_W_[p];
    if (link.movable_index >= 0) {
      const double qi = q(link.movable_index);
      const double qdi = qd(link.movable_index);
      if (link.joint_type == UrdfJointType::kPrismatic) {
        T_WL_[i].translation() += axis_W * qi;
      } else {
        T_WL_[i].linear() = T_WJ.linear() * Eigen::AngleAxisd(qi, link.axis_J).toRotationMatrix();
        w_WL_W_[i] += axis_W * qdi;
      }
      v_WL_W_[i] = v_WL_W_[p] + w_WL_W_[p].cross(T_WL_[i].translation() - T_WL_[p].translation());
      if (link.joint_type == UrdfJointType::kPrismatic) v_WL_W_[i] += axis_W * qdi;
    } else {
      v_WL_W_[i] = v_WL_W_[p] + w_WL_W_[p].cross(T_WL_[i].translation() - T_WL_[p].translation());
    }
  }
  for (const Body& body : bodies_) {
    const std::size_t g = static_cast<std::size_t>(body.group_link);
    const Eigen::Matrix3d& R_WG = T_WL_[g].linear();
    const Eigen::Vector3d r_W = R_WG * body.com_G;
    const Eigen::Vector3d p = T_WL_[g].translation() + r_W;
    const Eigen::Vector3d v = v_WL_W_[g] + w_WL_W_[g].cross(r_W);
    const Eigen::Quaterniond quat(R_WG);
    const dQuaternion ode_quat = {quat.w(), quat.x(), quat.y(), quat.z()};
    dBodySetPosition(body.id, p.x(), p.y(), p.z());
    dBodySetQuaternion(body.id, ode_quat);
    dBodySetLinearVel(body.id, v.x(), v.y(), v.z());
    dBodySetAngularVel(body.id, w_WL_W_[g].x(), w_WL_W_[g].y(), w_WL_W_[g].z());
  }
}

void UrdfWorld::set_state(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& quat_WB,
                          const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_W,
                          const Eigen::VectorXd& q_joints, const Eigen::VectorXd& qd_joints) {
  if (q_joints.size() != tau_.size() || qd_joints.size() != tau_.size()) {
    throw std::invalid_argument(tree_.source + ": set_state: expected " +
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

void UrdfWorld::step(double dt_s) {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const double tau = tau_(static_cast<Eigen::Index>(i));
    if (joints_[i].prismatic) {
      dJointAddSliderForce(joints_[i].id, tau);
    } else {
      dJointAddHingeTorque(joints_[i].id, tau);
    }
  }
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
  const LinkPlacement& place = placement_[link_index];
  const Body& body = bodies_[static_cast<std::size_t>(place.body)];
  const Eigen::Quaterniond quat_WG = body_quaternion(body.id);
  const Eigen::Vector3d p_Wb = to_eigen(dBodyGetPosition(body.id));
  p_WL = p_Wb + quat_WG * (place.T_GL.translation() - body.com_G);
  quat_WL = quat_WG * Eigen::Quaterniond(place.T_GL.linear());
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

const std::string& UrdfWorld::joint_name(std::size_t i) const {
  return tree_.links[static_cast<std::size_t>(tree_.joint_links[i])].joint_name;
}

int UrdfWorld::joint_index(std::string_view name) const { return tree_.joint_index(name); }

int UrdfWorld::link_index(std::string_view name) const { return tree_.link_index(name); }

dBodyID UrdfWorld::body(std::size_t link_index) const {
  return bodies_[static_cast<std::size_t>(placement_[link_index].body)].id;
}

}  // namespace moth::plant::ode
