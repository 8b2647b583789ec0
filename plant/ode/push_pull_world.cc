#include "plant/ode/push_pull_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plant/ode/standing_pose.h"

namespace moth::plant::ode {
namespace {

Eigen::Vector3d to_eigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Pose body_pose(dBodyID body) {
  const dReal* q = dBodyGetQuaternion(body);  // w x y z
  return Pose{to_eigen(dBodyGetPosition(body)), Eigen::Quaterniond(q[0], q[1], q[2], q[3])};
}

void express(const Wrench& about_point_W, const Eigen::Quaterniond& quat_WF, Wrench& in_frame) {
  const Eigen::Matrix3d R_FW = quat_WF.toRotationMatrix().transpose();
  in_frame.force_N = R_FW * about_point_W.force_N;
  in_frame.moment_Nm = R_FW * about_point_W.moment_Nm;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

PushPullWorld::PushPullWorld(const PushPullWorldModel& model) : model_(model) {
  const StepperModel& s = model_.stepper;
  require(s.max_contacts_per_pair >= 1 && s.max_contacts_per_pair <= 64,
          "push/pull world: stepper.max_contacts_per_pair: expected 1..64");
  require(s.quick_iterations >= 1, "push/pull world: stepper.quick_iterations: expected >= 1");
  require(model_.friction.mu_static >= model_.friction.mu_kinetic &&
              model_.friction.mu_kinetic >= 0.0 && model_.friction.slip_speed_threshold_mps > 0.0,
          "push/pull world: friction: expected mu_static >= mu_kinetic >= 0 and a positive slip "
          "speed threshold");

  ensure_ode_initialized();
  try {
    build();
  } catch (...) {
    // A refused model (an unknown frame, a tilted sole, ...) must not leak the half-built world.
    release();
    throw;
  }
}

void PushPullWorld::build() {
  const StepperModel& s = model_.stepper;
  world_ = dWorldCreate();
  space_ = dSimpleSpaceCreate(nullptr);
  robots_.reserve(model_.robots.size());
  for (const RobotPlacementModel& placement : model_.robots) build_robot(placement);
  dWorldSetGravity(world_, 0.0, 0.0, -model_.gravity_mps2);
  floor_ = dCreatePlane(space_, 0.0, 0.0, 1.0, 0.0);
  if (model_.with_object) build_object();
  configure_stepper();

  // Floor pairs: the object, then every robot geom (feet first in the record by body).
  if (object_geom_ != nullptr) {
    pairs_.push_back(
        Pair{.geom = object_geom_, .body = object_body_, .owner = -1, .part = Part::kObject});
  }
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const Robot& robot = robots_[r];
    dSpaceID space = robot.world->space();
    for (int g = 0; g < dSpaceGetNumGeoms(space); ++g) {
      dGeomID geom = dSpaceGetGeom(space, g);
      dBodyID body = dGeomGetBody(geom);
      const Part part = body == robot.left_foot_body    ? Part::kLeftFoot
                        : body == robot.right_foot_body ? Part::kRightFoot
                                                        : Part::kOther;
      pairs_.push_back(
          Pair{.geom = geom, .body = body, .owner = static_cast<int>(r), .part = part});
    }
  }
  const auto per_pair = static_cast<std::size_t>(s.max_contacts_per_pair);
  contact_scratch_.assign(per_pair, dContact{});
  contact_feedback_.assign(per_pair * pairs_.size(), dJointFeedback{});
  contact_records_.assign(per_pair * pairs_.size(), ContactRecord{});
  contact_group_ = dJointGroupCreate(0);

  weld_due_grasps();  // grasps at start
  read_sensors();
}

PushPullWorld::~PushPullWorld() { release(); }

void PushPullWorld::release() noexcept {
  if (contact_group_ != nullptr) dJointGroupDestroy(contact_group_);
  contact_group_ = nullptr;
  for (Robot& robot : robots_) {
    for (Grasp& grasp : robot.grasps) {
      if (grasp.joint != nullptr) dJointDestroy(grasp.joint);
      grasp.joint = nullptr;
    }
  }
  robots_.clear();  // their bodies, joints and spaces, before the world
  if (space_ != nullptr) dSpaceDestroy(space_);
  space_ = nullptr;
  if (world_ != nullptr) dWorldDestroy(world_);
  world_ = nullptr;
}

void PushPullWorld::build_object() {
  const ObjectModel& o = model_.object;
  require(o.size_m.minCoeff() > 0.0 && o.mass_kg > 0.0,
          "push/pull world: object: expected positive size and mass");
  object_body_ = dBodyCreate(world_);
  dMass mass;
  dMassSetBoxTotal(&mass, o.mass_kg, o.size_m.x(), o.size_m.y(), o.size_m.z());
  dBodySetMass(object_body_, &mass);
  dBodySetPosition(object_body_, o.x_m, o.y_m, model_.object_lift_m + 0.5 * o.size_m.z());
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0.0, 0.0, 1.0, o.yaw_rad);
  dBodySetRotation(object_body_, R);
  object_geom_ = dCreateBox(space_, o.size_m.x(), o.size_m.y(), o.size_m.z());
  dGeomSetBody(object_geom_, object_body_);
}

void PushPullWorld::build_robot(const RobotPlacementModel& placement) {
  Robot robot;
  UrdfWorldOptions options;
  options.urdf = placement.urdf;
  robot.world = std::make_unique<UrdfWorld>(placement.urdf_path, options, world_, space_);
  const control::rbd::Model& rbd = robot.world->model();
  const std::string who = "robot '" + placement.name + "' (" + placement.urdf_path + ")";
  robot.servo = make_joint_servo(rbd, placement.servo);
  const Eigen::Index n = rbd.njoints;
  const Eigen::VectorXd q0 =
      placement.q0_rad.size() == 0 ? Eigen::VectorXd::Zero(n) : placement.q0_rad;
  const StandingPose pose =
      standing_pose(rbd, q0, placement.left_sole_frame, placement.right_sole_frame,
                    placement.base_x_m, placement.base_y_m, placement.yaw_rad);
  robot.world->set_state(pose.p_WB, pose.quat_WB, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                         q0, Eigen::VectorXd::Zero(n));
  robot.left_sole = robot.world->link_index(placement.left_sole_frame);
  robot.right_sole = robot.world->link_index(placement.right_sole_frame);
  robot.left_foot_body = robot.world->body(static_cast<std::size_t>(robot.left_sole));
  robot.right_foot_body = robot.world->body(static_cast<std::size_t>(robot.right_sole));

  RobotData& d = robot.data;
  d.q_rad = q0;
  d.qdot_radps = Eigen::VectorXd::Zero(n);
  d.tau_Nm = Eigen::VectorXd::Zero(n);
  d.phi_ref_rad = q0;

  robot.grasps.reserve(placement.grasps.size());
  for (const GraspModel& g : placement.grasps) {
    require(model_.with_object, who + ": grasp of '" + g.handle + "' but the world has no object");
    const int hand = robot.world->link_index(g.hand_frame);
    require(hand >= 0, who + ": grasp: no hand frame '" + g.hand_frame + "'");
    const auto handle = std::find_if(model_.object.handles.begin(), model_.object.handles.end(),
                                     [&](const HandleModel& h) { return h.name == g.handle; });
    require(handle != model_.object.handles.end(),
            who + ": grasp: the object has no handle '" + g.handle + "'");
    Grasp grasp;
    grasp.hand_link = hand;
    grasp.hand_body = robot.world->body(static_cast<std::size_t>(hand));
    grasp.handle_O = handle->position_O_m;
    grasp.weld_time_s = g.weld_time_s;
    robot.grasps.push_back(grasp);
  }
  d.grasps.assign(robot.grasps.size(), GraspData{});
  robots_.push_back(std::move(robot));
}

void PushPullWorld::configure_stepper() {
  const StepperModel& s = model_.stepper;
  dWorldSetERP(world_, s.erp);
  dWorldSetCFM(world_, s.cfm);
  dWorldSetQuickStepNumIterations(world_, s.quick_iterations);
  dWorldSetQuickStepW(world_, s.quick_sor_w);
  dWorldSetContactSurfaceLayer(world_, s.contact_surface_layer_m);
  dWorldSetContactMaxCorrectingVel(world_, s.contact_max_correcting_vel_mps);
  dWorldSetAutoDisableFlag(world_, 0);
  if (!model_.with_object) return;
  // The weld joints exist from configure, disabled until their time: creating an ODE joint
  // allocates, enabling one does not. Feedback lives in the Grasp (reserved, never moved).
  for (Robot& robot : robots_) {
    for (Grasp& grasp : robot.grasps) {
      grasp.joint = dJointCreateFixed(world_, nullptr);
      dJointAttach(grasp.joint, grasp.hand_body, object_body_);
      dJointSetFeedback(grasp.joint, &grasp.feedback);
      dJointDisable(grasp.joint);
    }
  }
}

void PushPullWorld::weld_due_grasps() {
  if (object_body_ == nullptr) return;
  const Pose object = body_pose(object_body_);
  for (Robot& robot : robots_) {
    for (std::size_t g = 0; g < robot.grasps.size(); ++g) {
      Grasp& grasp = robot.grasps[g];
      GraspData& out = robot.data.grasps[g];
      if (out.welded || grasp.weld_time_s > time_s_ + 1e-12) continue;
      Eigen::Vector3d p, v, w;
      Eigen::Quaterniond quat;
      robot.world->link_state(static_cast<std::size_t>(grasp.hand_link), p, quat, v, w);
      const Eigen::Vector3d handle_W = object.p_W + object.quat_W * grasp.handle_O;
      out.hand_to_handle_at_weld_m = (p - handle_W).norm();
      dJointSetFixed(grasp.joint);  // keeps the relative pose it finds
      dJointEnable(grasp.joint);
      out.welded = true;
    }
  }
}

void PushPullWorld::set_joint_reference(std::size_t r,
                                        const Eigen::Ref<const Eigen::VectorXd>& phi_ref_rad) {
  RobotData& d = robots_[r].data;
  const Eigen::Index n = std::min(d.phi_ref_rad.size(), phi_ref_rad.size());
  d.phi_ref_rad.head(n) = phi_ref_rad.head(n);
}

void PushPullWorld::set_object_external_force(const Eigen::Vector3d& force_W_N,
                                              const Eigen::Vector3d& point_O_m) {
  object_force_W_ = force_W_N;
  object_force_point_O_ = point_O_m;
}

void PushPullWorld::make_contacts() {
  dJointGroupEmpty(contact_group_);
  contact_count_ = 0;
  const int per_pair = model_.stepper.max_contacts_per_pair;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    Pair& pair = pairs_[p];
    const int n = dCollide(pair.geom, floor_, per_pair, &contact_scratch_[0].geom,
                           static_cast<int>(sizeof(dContact)));
    for (int i = 0; i < n; ++i) {
      dContact& c = contact_scratch_[static_cast<std::size_t>(i)];
      const Eigen::Vector3d normal = to_eigen(c.geom.normal);  // pushes pair.body out
      dVector3 point_vel;
      dBodyGetPointVel(pair.body, c.geom.pos[0], c.geom.pos[1], c.geom.pos[2], point_vel);
      const FrictionChoice f = choose_friction(model_.friction, normal, to_eigen(point_vel),
                                               pair.last_tangential_force_W);
      c.surface.mode =
          dContactApprox1 | dContactFDir1 | dContactMu2 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = f.mu;
      c.surface.mu2 = f.mu2;
      c.surface.soft_erp = model_.stepper.erp;
      c.surface.soft_cfm = model_.stepper.cfm;
      c.fdir1[0] = f.fdir1_W.x();
      c.fdir1[1] = f.fdir1_W.y();
      c.fdir1[2] = f.fdir1_W.z();
      dJointID joint = dJointCreateContact(world_, contact_group_, &c);
      dJointAttach(joint, pair.body, nullptr);
      dJointSetFeedback(joint, &contact_feedback_[contact_count_]);
      contact_records_[contact_count_] =
          ContactRecord{.pair = static_cast<int>(p), .sliding = f.sliding};
      ++contact_count_;
    }
  }
}

void PushPullWorld::step(double dt_s) {
  for (Robot& robot : robots_) {
    RobotData& d = robot.data;
    servo_torques(robot.servo, d.phi_ref_rad, d.q_rad, d.qdot_radps, d.tau_Nm);
    robot.world->set_joint_torques(d.tau_Nm);
    robot.world->apply_joint_torques();
  }
  weld_due_grasps();
  if (object_body_ != nullptr && !object_force_W_.isZero(0.0)) {
    dBodyAddForceAtRelPos(object_body_, object_force_W_.x(), object_force_W_.y(),
                          object_force_W_.z(), object_force_point_O_.x(), object_force_point_O_.y(),
                          object_force_point_O_.z());
  }
  make_contacts();
  if (model_.stepper.kind == Stepper::kExact) {
    dWorldStep(world_, dt_s);
  } else {
    dWorldQuickStep(world_, dt_s);
  }
  time_s_ += dt_s;
  read_sensors();
}

void PushPullWorld::read_sensors() {
  // Per pair sums of the contact feedback (force on the pair's body, torque about its COM).
  for (Robot& robot : robots_) {
    RobotData& d = robot.data;
    d.left_foot.wrench_W = Wrench{};
    d.right_foot.wrench_W = Wrench{};
    d.left_foot.contacts = d.right_foot.contacts = 0;
    d.left_foot.sliding_contacts = d.right_foot.sliding_contacts = 0;
    d.other_floor_contacts = 0;
  }
  object_data_.floor_W = Wrench{};
  object_data_.contacts = object_data_.sliding_contacts = 0;
  for (Pair& pair : pairs_) pair.last_tangential_force_W.setZero();

  for (std::size_t k = 0; k < contact_count_; ++k) {
    const ContactRecord& rec = contact_records_[k];
    Pair& pair = pairs_[static_cast<std::size_t>(rec.pair)];
    const dJointFeedback& fb = contact_feedback_[k];
    const Eigen::Vector3d f = to_eigen(fb.f1);
    const Eigen::Vector3d t_com = to_eigen(fb.t1);
    pair.last_tangential_force_W += Eigen::Vector3d(f.x(), f.y(), 0.0);
    if (pair.part == Part::kObject) {
      object_data_.floor_W.force_N += f;
      object_data_.floor_W.moment_Nm += t_com;
      ++object_data_.contacts;
      object_data_.sliding_contacts += rec.sliding ? 1 : 0;
      continue;
    }
    RobotData& d = robots_[static_cast<std::size_t>(pair.owner)].data;
    if (pair.part == Part::kOther) {
      ++d.other_floor_contacts;
      continue;
    }
    FootData& foot = pair.part == Part::kLeftFoot ? d.left_foot : d.right_foot;
    // Summed about the foot body's COM here; moved to the sole origin below.
    foot.wrench_W.force_N += f;
    foot.wrench_W.moment_Nm += t_com;
    ++foot.contacts;
    foot.sliding_contacts += rec.sliding ? 1 : 0;
  }

  for (Robot& robot : robots_) {
    RobotData& d = robot.data;
    UrdfWorld& world = *robot.world;
    world.joint_positions(d.q_rad);
    world.joint_velocities(d.qdot_radps);
    world.base_state(d.base.p_W, d.base.quat_W, d.v_base_W, d.w_base_W);
    for (int side = 0; side < 2; ++side) {
      FootData& foot = side == 0 ? d.left_foot : d.right_foot;
      const int sole = side == 0 ? robot.left_sole : robot.right_sole;
      dBodyID body = side == 0 ? robot.left_foot_body : robot.right_foot_body;
      Eigen::Vector3d v, w;
      world.link_state(static_cast<std::size_t>(sole), foot.sole.p_W, foot.sole.quat_W, v, w);
      const Eigen::Vector3d com = to_eigen(dBodyGetPosition(body));
      foot.wrench_W.moment_Nm += (com - foot.sole.p_W).cross(foot.wrench_W.force_N);
      express(foot.wrench_W, foot.sole.quat_W, foot.wrench_sole);
    }
    for (std::size_t g = 0; g < robot.grasps.size(); ++g) {
      const Grasp& grasp = robot.grasps[g];
      GraspData& out = d.grasps[g];
      Eigen::Vector3d v, w;
      world.link_state(static_cast<std::size_t>(grasp.hand_link), out.hand.p_W, out.hand.quat_W, v,
                       w);
      if (!out.welded) {
        out.wrench_W = Wrench{};
        out.wrench_hand = Wrench{};
        continue;
      }
      // body1 of the weld is the hand: f1 is the object's force on the hand, t1 its moment
      // about the hand body's COM.
      const Eigen::Vector3d f = to_eigen(grasp.feedback.f1);
      const Eigen::Vector3d com = to_eigen(dBodyGetPosition(grasp.hand_body));
      out.wrench_W.force_N = f;
      out.wrench_W.moment_Nm = to_eigen(grasp.feedback.t1) + (com - out.hand.p_W).cross(f);
      express(out.wrench_W, out.hand.quat_W, out.wrench_hand);
    }
  }

  if (object_body_ != nullptr) {
    object_data_.pose = body_pose(object_body_);
    object_data_.v_W = to_eigen(dBodyGetLinearVel(object_body_));
    object_data_.w_W = to_eigen(dBodyGetAngularVel(object_body_));
    const double cos_tilt = object_data_.pose.quat_W.toRotationMatrix()(2, 2);
    object_data_.tilt_rad = std::acos(std::clamp(cos_tilt, -1.0, 1.0));
  }
}

double PushPullWorld::total_weight_N() const {
  double mass = model_.with_object ? model_.object.mass_kg : 0.0;
  for (const Robot& robot : robots_) mass += robot.world->total_mass_kg();
  return mass * model_.gravity_mps2;
}

}  // namespace moth::plant::ode
