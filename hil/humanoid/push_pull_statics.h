#pragma once
// Can this push/pull stand? The quasi-static balance of a scenario's settled world, before a
// single generator step: the object's breakaway force against what the robots' feet can hold
// (Coulomb, the world's mu on feet and object alike), and each robot's tipping force, the
// horizontal hand load at which its centre of pressure reaches the edge of its support polygon
// (feet side by side: the soles' rectangles' extreme in the load's direction). Neither the
// thesis' QP (eq. 4.3-4.16) nor its PD (eq. 4.17) has a term for either. The friction figure
// binds whatever the generator does: robots and object together meet the floor only through
// the feet and the object's base, so the feet must hold the object's friction (lift aside). The
// tipping figure is the robot alone with its hands passing forces; the welded grasps (§4.2.1)
// can also pass a pitch moment, which hand_moment_to_stand_Nm sizes: a generator that had the
// wrists pass it (and the object take it) could stand where tipping_force_N says it tips.
// `moth statics` prints them; hil/humanoid/README.md, "Statics", has the figures of the shipped
// files.
//
// Model (sagittal plane, world x; vertical hand forces and the dynamics left out): the robot's
// weight m g at its centre of mass x_c, a horizontal hand load F at height h above the soles;
// about the edge x_e it tips when F h > m g |x_c - x_e|. A lift L (the robots carrying part of
// the object's weight, the hands pulled down by it) moves the object's normal force to the
// robots' feet and adds L d_h to the restoring moment (d_h the signed lever below: negative
// when the hands reach past the edge, as a puller's past its toes); the figures say how much L
// each condition needs.
#include <string>
#include <vector>

#include "hil/scenario/scenario.h"

namespace moth::hil {

struct PushPullShared;  // push_pull_tasks.h, which keeps the load-time result as `statics`

struct RobotStatics {
  std::string name;
  double mass_kg{0.0};
  double weight_N{0.0};
  // +1: the robot drives the object towards +x (its hand_ref_offset_m x > 0), so the object
  // loads its hands towards -x; -1 the other way; 0: no x offset, no tipping figures (NaN).
  int drive_sign_x{0};
  double com_x_m{0.0};
  double hand_x_m{0.0};       // mean of the grasps
  double hand_height_m{0.0};  // mean grasp height above the mean sole plane
  double tip_edge_x_m{0.0};   // the support polygon's extreme on the load's side
  // Signed levers drive_sign (x - x_e): positive on the side the robot leans into; a negative
  // com_lever_m means the centre of mass is already outside the polygon.
  double com_lever_m{0.0};
  double hand_lever_m{0.0};
  double tipping_force_N{0.0};  // m g com_lever / h: the largest horizontal hand load it holds
  // The pitch moment (summed over the grasps, in the sense that rolls the robot towards the
  // object) the object must pass to the hands for the robot to hold its equal share of the
  // breakaway force flat-footed without lift: max(0, F_share h - m g com_lever). 0 when it stands
  // on forces alone; NaN without tipping figures.
  double hand_moment_to_stand_Nm{0.0};
};

struct PushPullStatics {
  double mu_static{0.0}, mu_kinetic{0.0};
  double object_weight_N{0.0};
  double breakaway_force_N{0.0};  // mu_s m_o g: the horizontal load that starts the object
  double sliding_force_N{0.0};    // mu_k m_o g: what keeps it sliding
  double robots_weight_N{0.0};
  double feet_friction_N{0.0};  // mu_s m_r g, all robots' feet together, no lift
  // The smallest lift with which the feet hold the breakaway force: mu_s (W_r + L) >=
  // mu_s (W_o - L), so (W_o - W_r) / 2, whatever mu; 0 when the robots outweigh the object.
  double lift_for_friction_N{0.0};
  double tipping_force_N{0.0};  // the robots' tipping forces summed (NaN if one has none)
  // The smallest lift, shared equally, with which each robot holds an equal share of the
  // breakaway force without tipping: n m g d_c + L d_h >= mu_s (W_o - L) h per robot, solved for
  // L with each robot's own levers; the largest over the robots. 0 when none is needed.
  double lift_to_stand_N{0.0};
  // The heaviest object (same mu, same world otherwise) the feet hold without lift: the robots'
  // own mass, for any mu_s > 0; and the heaviest every robot holds its equal share of standing
  // on forces alone: min over the robots of n tipping_force / (mu_s g) (NaN when a robot has no
  // figures; infinite at mu_s = 0 for robots that stand unloaded).
  double max_object_mass_feet_hold_kg{0.0};
  double max_object_mass_to_stand_kg{0.0};
  bool feet_hold{false};  // feet_friction_N >= breakaway_force_N
  // Every robot holds its equal share of the breakaway force without lift (lift_to_stand_N is
  // 0), which the summed tipping force alone would not say for a weak robot beside a strong one.
  bool robots_stand{false};
  std::vector<RobotStatics> robots;
};

// The horizontal hand load at which the robot tips while the object also pushes its hands up
// by hand_force_up_N (world z, the sum over the hands; negative: pulls them down, the robot
// carrying part of the object): (m g d_c - F_up d_h) / h. NaN without tipping figures.
double tipping_force_N(const RobotStatics& robot, double hand_force_up_N);

// From the world as it stands (settle_world first; the builder does both at load). The soles'
// rectangles come from the generators' configs (the robot files' sole boxes); a robot without them
// gets NaN tipping figures. No allocation beyond the result's vector; not for the cycle.
PushPullStatics push_pull_statics(const PushPullShared& shared);

// Scenario warnings (printed by moth run and moth check-config, in summary.json) for a world
// that cannot start its object with the robots standing; keys stable for scripts.
inline constexpr const char* kFeetCannotHold = "push_pull_feet_cannot_hold";
inline constexpr const char* kRobotsTip = "push_pull_robots_tip";
std::vector<ScenarioWarning> statics_warnings(const PushPullStatics& statics);

}  // namespace moth::hil
