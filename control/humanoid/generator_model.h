#pragma once
// The immutable part of one robot's motion generator (thesis ch. 3-4): the rbd model with its
// virtual masses, the frames the tasks use, the weights, gains, bounds and limits, and the
// problem's dimensions. Built once at configure time by make_generator_model.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "control/rbd/model.h"

namespace moth::control::humanoid {

using rbd::Vector3;
using rbd::Vector6;

// Index of the two hands and the two feet in every per-limb array.
inline constexpr int kRight = 0;
inline constexpr int kLeft = 1;

enum class GeneratorKind : std::uint8_t {
  kQp,  // the proposed QP (eq. 4.3-4.16): torque + hand objective, virtual-mass friction
  kQpNoJointTorque,  // the same QP without the joint-torque term (a tiny regularisation instead)
  kQpFrictionCone,  // the QP with the approximated friction cone (eq. 4.9) instead of eq. 4.10-4.11
  kPd,              // the conventional controller of eq. 4.17
};

const char* generator_kind_name(GeneratorKind kind);

enum class LimitState : std::uint8_t {
  kReference,  // eq. 4.16 on (phi_ref, phi_dot_ref) against the window around the measured phi
  kMeasured,   // eq. 4.16 on the measured (phi, phi_dot), as the thesis writes it
};

// Which QPs a generator copies into its recorder (control/qp QpRecorder, `.qpd` dumps).
struct DumpSchedule {
  int first_cycles{0};  // record cycles 0 .. first_cycles - 1
  int every_k{0};       // and, if > 0, every k-th cycle after those
  int capacity{0};      // slots reserved at configure time; 0: no recording
};

// A sole's support polygon as a rectangle in the sole frame [m] (x forward, y left).
struct SoleRectangle {
  double x_min_m{0.0}, x_max_m{0.0}, y_min_m{0.0}, y_max_m{0.0};
};

struct GeneratorConfig {
  GeneratorKind kind{GeneratorKind::kQp};
  double dt_s{1e-3};

  // Frames (URDF link names). Hands are the task frames (p_hand); the support sole is the frame
  // J_FtH starts from (eq. 4.5); the other sole is held still relative to it.
  std::array<std::string, 2> hand_frames{"r_hand", "l_hand"};
  std::array<std::string, 2> sole_frames{"r_sole", "l_sole"};
  int support_foot{kRight};

  // Virtual masses (Tables 4.1-4.2: 4000 kg at hands and feet; ch. 3: feet 1000, hands 500).
  double hand_virtual_mass_kg{4000.0};
  double foot_virtual_mass_kg{4000.0};

  // Objective, eq. 4.3: w1 tau_n^T tau_n + w2 |B_O (p_ddot_d - p_ddot_hand)|^2 per hand.
  double torque_weight{1.0};  // w1
  double hand_weight{1.0e3};  // w2 [1 / (m/s^2)^2]
  // Posture term (moth's addition, README.md "Posture"): w3 |phi_ddot - a_post|^2 with
  // a_post = k_p (phi_0 - phi) - k_v phi_dot, phi_0 the posture at the first cycle. Eq. 4.3
  // leaves the stance's internal motions (waist height, chest, neck) to the torque term alone,
  // whose minimum is the torque-free fall; this holds them. 0 disables it.
  double posture_weight{1.0};  // w3 [1 / (rad/s^2)^2]
  double posture_kp_per_s2{25.0};
  double posture_kv_per_s{10.0};
  // QP w/o JT: eps |phi_ddot|^2 replaces the torque term so the Hessian stays positive definite.
  double no_torque_regularisation{1e-6};

  // Hand reference, eq. 4.4 (diagonal K_p [1/s^2], K_v [1/s]; linear rows first).
  Vector6 hand_kp_per_s2{(Vector6() << 100, 100, 100, 100, 100, 100).finished()};
  Vector6 hand_kv_per_s{(Vector6() << 20, 20, 20, 20, 20, 20).finished()};
  // p_r = FK(phi_ref) + offset (§4.3.1) when true; else p_r comes in GeneratorIn::hand_ref_W.
  bool hand_ref_from_command{false};
  Vector3 hand_ref_offset_m{0.025, 0.0, 0.0};  // p_hand,off (Table 4.2), world axes
  // With hand_ref_from_command: the rows eq. 4.8 constrains (y, orientation) take the hands'
  // pose at the first cycle (the grasp) instead of FK(phi_ref), README.md "Feasibility".
  bool hold_constrained_hand_rows{true};

  // Bounds on the hands' x and z acceleration (the inequality under eq. 4.8) [m/s^2].
  double hand_acc_x_min_m_s2{-2.0}, hand_acc_x_max_m_s2{2.0};
  double hand_acc_z_min_m_s2{-2.0}, hand_acc_z_max_m_s2{2.0};

  // Other foot held relative to the support foot: its relative acceleration is -kv * velocity.
  bool hold_other_foot{true};
  double foot_hold_kv_per_s{20.0};

  // Friction, eq. 4.10 (static coefficient).
  double friction_mu{0.8};
  // Rows of the linearised eq. 4.10 per foot (README.md, "Friction rows"). 0: the thesis' two
  // rows, |t.f| <= mu f_z along the previous force's direction t, which leave the orthogonal
  // component n.f free. delta in (0, 1): four rows, |t.f| <= sqrt(1 - delta^2) mu f_z and
  // |n.f| <= delta mu f_z, a rectangle inscribed in the cone (Cond >= 0 guaranteed).
  double friction_side_fraction{0.2};
  // Add the measured hand wrench's share to the foot force estimate (README: "Zero momentum").
  bool hand_load_feedforward{false};

  // Joint-acceleration bounds, eq. 4.16 (mu_p [1/s^2], mu_v [1/s]).
  double limit_position_gain_per_s2{400.0};
  double limit_velocity_gain_per_s{40.0};
  // The state eq. 4.16 is evaluated on (README.md, "Feasibility"): the reference the generator
  // integrates (phi_ref, phi_dot_ref), or the measured phi, phi_dot (the thesis' literal form).
  LimitState limit_state{LimitState::kReference};

  // Feasibility (README.md, "Feasibility"). When the exact QP fails, it is solved again with the
  // 8 rows of eq. 4.8 softened by a slack penalised w |s|^2 (everything else stays hard);
  // 0: no second solve.
  double relaxed_slack_weight{1.0e6};  // w [1 / (m/s^2)^2]
  // When no QP is solved: phi_ddot = -k phi_dot_ref clipped into eq. 4.16, which brakes the
  // reference to rest; 0: phi_ddot = 0, which keeps phi_dot_ref (the reference drifts).
  double fallback_damping_per_s{20.0};
  // First-order low-pass (cut-off [Hz]) on the measured phi_dot before any term uses it;
  // 0: unfiltered.
  double velocity_filter_hz{0.0};
  // First-order low-pass (cut-off [Hz]) on the velocity part M_vir Jdot* phi_dot of the foot
  // force estimate (eq. 4.11-4.12); 0: unfiltered.
  double foot_bias_filter_hz{0.0};
  // Soles (moth's addition, README.md "Soles: centre of pressure and the ankles' window"):
  // each sole's support rectangle in its sole frame, for the measured centre of pressure
  // (GeneratorOut) and, with ankle_cop_window, a torque window on the two joints nearest each
  // sole (the ankle), narrowed every cycle from the measured foot wrench to the torques that
  // keep the centre of pressure at least cop_margin_m inside the rectangle.
  bool sole_support_set{false};
  std::array<SoleRectangle, 2> sole_support{};  // right, left (as sole_frames)
  bool ankle_cop_window{false};
  double cop_margin_m{0.02};
  // Below this normal force a foot counts as unloaded (no centre of pressure), and the window
  // assumes at least it (a lifted foot still holds its ankle) [N].
  double cop_min_normal_force_N{20.0};
  // Joint servo gains P of eq. 4.13 [N m/rad], one per joint; empty: tau_max / 0.05 rad.
  Eigen::VectorXd servo_gain_Nm_per_rad;
  // The servo's damping D (tau = P (phi_ref - phi) - D phi_dot) [N m s/rad], one per joint;
  // empty: none. Only the ankles' balance window reads it (the torque it must leave room for).
  Eigen::VectorXd servo_damping_Nms_per_rad;
  // How much later than the measurement the reference acts beyond the next step: 0 when the
  // plant steps on phi_ref in the cycle it was written, one period when it steps concurrently
  // (hil/humanoid/README.md; GeneratorTask sets it at configure from the executive's mode).
  // The torque window of eq. 4.14 (and eq. 4.16's position term) is
  // taken around phi + latency * phi_dot, the angle when the reference acts, so that the servo
  // demand P (phi_ref - phi) stays within tau_max there.
  double command_latency_s{0.0};

  // Approximated friction cone (kQpFrictionCone): m edges per foot, eps on the coefficients.
  int cone_edges{4};
  double cone_regularisation{1e-6};

  // PD (kPd): damping lambda of the pseudo-inverse J^T (J J^T + lambda^2 I)^-1.
  double pd_damping{1e-3};

  // Factorise H with StructuredHessianFactor (QR of [sqrt(w1) N H*; C], more accurate); false:
  // the solver's Cholesky of the formed H (fewer flops: README.md, "Benchmarks").
  bool structured_factor{true};
  // Warm start each solve from the previous cycle's active set (off: cold, for comparisons).
  bool warm_start{true};

  DumpSchedule dump{};
};

struct GeneratorModel {
  rbd::Model robot;  // with the four virtual masses welded at hands and soles
  GeneratorConfig config;
  int n{0};  // joints
  std::array<int, 2> hand_frame{-1, -1};
  std::array<int, 2> sole_frame{-1, -1};
  std::array<int, 2> hand_vm{-1, -1};  // index into robot.virtual_masses
  std::array<int, 2> foot_vm{-1, -1};
  int support{kRight};  // support foot index
  int other{kLeft};

  Eigen::VectorXd tau_max_Nm;                                // effort limits (n)
  Eigen::VectorXd tau_min_Nm;                                // -tau_max_Nm
  // The (up to) two movable joints nearest each sole, sole side first; -1: none.
  std::array<std::array<int, 2>, 2> ankle_joint{{{-1, -1}, {-1, -1}}};
  Eigen::VectorXd inv_tau_max;                               // N of eq. 4.2 (diagonal)
  Eigen::VectorXd servo_gain;                                // P (n)
  Eigen::VectorXd servo_damping;                             // D (n), zero if not given
  Eigen::VectorXd position_min, position_max, velocity_max;  // structural limits (n)

  // QP dimensions (0 for kPd).
  int nx{0};    // decision variables: phi_ddot (n), plus 2 m cone coefficients
  int m_eq{0};  // 8 hand rows (B_c: y + orientation), 6 other-foot rows, 6 cone rows
  int m_in{0};  // 4 hand-acceleration rows, 2 or 4 friction rows per foot (not for the cone)
  int friction_rows_per_foot{0};
  // Row offsets inside A_eq and A.
  int eq_hand{0}, eq_foot{0}, eq_cone{0};
  int in_hand{0}, in_friction{0};
  Eigen::Matrix<double, 3, Eigen::Dynamic> cone_basis;  // unit edges beta_i (3 x m)
};

// Loads nothing: takes the robot model (rbd::load_urdf_file) and the config, welds the virtual
// masses, resolves frames and limits. Throws std::invalid_argument naming the key or frame on
// bad input (unknown frame, non-positive mass or gain, joint without effort limit).
[[nodiscard]] GeneratorModel make_generator_model(rbd::Model robot, const GeneratorConfig& config);

}  // namespace moth::control::humanoid
