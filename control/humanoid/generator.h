#pragma once
// One robot's motion generator at every 1 ms cycle (thesis ch. 3-4): the proposed QP, the QP
// without the joint-torque term, the QP with the approximated friction cone, or the PD of
// eq. 4.17 (GeneratorConfig::kind). Model / Data / step: GeneratorData is sized once from the
// model; step() allocates nothing, locks nothing and logs nothing (tests/control/humanoid).
//
// Signs: every force here is the force ON THE ROBOT (ground on the feet, object on the hands);
// the foot force estimate is f = g_part - M_foot(vir) B_P p_ddot_foot (README.md, "Foot force").
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "control/humanoid/generator_model.h"
#include "control/qp/instance.h"
#include "control/qp/problem.h"
#include "control/qp/solver.h"
#include "control/qp/structured_hessian.h"
#include "control/rbd/data.h"

namespace moth::control::humanoid {

struct GeneratorIn {
  explicit GeneratorIn(const GeneratorModel& model);
  Eigen::VectorXd q;  // nq: [base position; base quaternion (x y z w); phi] (measured)
  Eigen::VectorXd v;  // nv: [base twist; phi_dot]; the base twist is not used (zero momentum)
  // Measured F/T: force on the robot [f (N); n (N m)]. Feet in sole axes, hands in world axes.
  std::array<Vector6, 2> foot_wrench_sole{Vector6::Zero(), Vector6::Zero()};
  std::array<Vector6, 2> hand_wrench_W{Vector6::Zero(), Vector6::Zero()};
  // p_r per hand (world), used unless config.hand_ref_from_command.
  std::array<rbd::Transform, 2> hand_ref_W{};
};

struct GeneratorOut {
  explicit GeneratorOut(const GeneratorModel& model);
  Eigen::VectorXd phi_ddot;     // n [rad/s^2]: the generator's joint acceleration
  Eigen::VectorXd phi_ref;      // n [rad]: the servo reference (phi_ddot integrated twice)
  Eigen::VectorXd phi_dot_ref;  // n [rad/s]
  Eigen::VectorXd tau_n;        // n: N (H* phi_ddot + c* + g*), the model's normalised torque
  std::array<Vector3, 2> foot_force_estimate_N{};  // ground on robot, world axes (eq. 4.11)
  std::array<double, 2> cond_estimated_N{};        // eq. 4.18 on the estimate
  std::array<double, 2> cond_measured_N{};         // eq. 4.18 on the measured foot force
  // Measured centre of pressure (sole frame, x y) and its distance to the sole's nearest edge;
  // NaN when the foot is unloaded or its rectangle unknown (sole_support.h).
  std::array<Eigen::Vector2d, 2> cop_sole_m{};
  std::array<double, 2> cop_edge_margin_m{};
  std::array<Vector6, 2> hand_acc_W{};             // J_FtH phi_ddot + J_FtH_dot phi_dot
  std::array<Vector6, 2> hand_acc_desired_W{};     // p_ddot_d (eq. 4.4)
  std::array<rbd::Transform, 2> hand_ref_W{};      // p_r used this cycle
  qp::QpStatus status{qp::QpStatus::kOptimal};     // kOptimal for the PD
  int iterations{0};
  int active_constraints{0};
  // Cycles since configure whose phi_ddot is the fallback (no QP solution: the exact QP and,
  // if enabled, the relaxed one both failed).
  std::uint64_t failures{0};
  // Cycles since configure where eq. 4.8 could not be met and the relaxed QP was used.
  std::uint64_t relaxed_count{0};
  bool fallback{false};  // this cycle's phi_ddot is the fallback (README.md, "Feasibility")
  bool relaxed{false};   // this cycle's phi_ddot is the relaxed QP's
  double hand_equality_residual{0.0};  // max |B_c (p_ddot_hand - p_ddot_d)| [m/s^2, rad/s^2]
};

struct GeneratorData {
  explicit GeneratorData(const GeneratorModel& model);

  rbd::Data rbd;          // the measured state
  rbd::Data rbd_ref;      // kinematics of phi_ref (p_r from the command)
  Eigen::VectorXd q_ref;  // nq scratch

  // Per-step terms (n = joints).
  std::array<rbd::Matrix6X, 2> J_hand;  // J_FtH of each hand from the support sole
  std::array<Vector6, 2> Jdot_hand_qd{};
  rbd::Matrix6X J_foot;  // J_FtH of the other sole from the support sole
  Vector6 Jdot_foot_qd{Vector6::Zero()};
  std::array<rbd::Matrix3X, 2> A_foot;  // foot force estimate f = A phi_ddot + b (3 x n)
  std::array<Vector3, 2> b_foot{};
  rbd::Matrix6X J_scratch;
  std::array<Vector6, 2> p_ddot_d{};
  std::array<rbd::Transform, 2> hand_grasp_W{};  // the hands' pose at the first cycle
  std::array<Vector6, 2> hand_vel{};
  Eigen::VectorXd tau_bias;  // c* + g*
  Eigen::VectorXd qd;        // phi_dot

  // QP (sized nx, m_eq, m_in).
  Eigen::MatrixXd H, J0, A_eq, A, NH, C;
  Eigen::VectorXd g, b_eq, lb_A, ub_A, lb, ub, d, Ntau, e;
  qp::StructuredHessianFactor factor;
  Eigen::MatrixXd identity_n;  // M for the QP w/o JT's regularisation
  qp::QpSolver solver;
  qp::QpResult result;
  // The relaxed QP (qp_relaxation.cc): eq. 4.8's rows as penalised task rows under C, its own
  // H, g, J0, equalities (the rows after the hand rows) and solver.
  Eigen::MatrixXd C_relaxed, H_relaxed, J0_relaxed, A_eq_relaxed;
  Eigen::VectorXd e_relaxed, g_relaxed, b_eq_relaxed;
  qp::QpSolver solver_relaxed;
  qp::QpResult result_relaxed;
  bool warm_relaxed{false};
  bool factor_relaxed_ok{false};
  Eigen::VectorXd bound_lo, bound_hi;  // n: the fallback's copy of eq. 4.16
  qp::QpSettings settings;
  bool warm{false};
  bool factor_ok{false};  // J0 holds this cycle's structured factor

  // PD (stacked task rows).
  Eigen::MatrixXd J_task, JJt;
  Eigen::VectorXd r_task, y_task;
  Eigen::LDLT<Eigen::MatrixXd> JJt_ldlt;

  // State carried between cycles.
  bool started{false};
  std::int64_t cycle{0};
  std::array<Vector3, 2> previous_foot_force{};  // linearisation point of eq. 4.10
  Eigen::VectorXd phi_ref, phi_dot_ref;
  Eigen::VectorXd qd_filtered;                  // velocity_filter_hz's state
  Eigen::VectorXd phi_window;                   // phi + command_latency * phi_dot (eq. 4.14's)
  Eigen::VectorXd tau_lo_Nm, tau_hi_Nm;         // eq. 4.14's torque window (sole_support.h)
  std::array<Vector3, 2> foot_bias_filtered{};  // foot_bias_filter_hz's state (Jdot* phi_dot)
  std::uint64_t fallback_count{0};
  std::uint64_t relaxed_count{0};
  Eigen::VectorXd posture;  // phi_0 of the posture term

  qp::QpRecorder recorder;  // reserved when config.dump.capacity > 0
};

// One cycle. The first call (or after reset) starts the reference at the measured phi, phi_dot.
void step(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in,
          GeneratorOut& out);
void reset(GeneratorData& data);

// Reserves the recorder for model.config.dump (nothing for the PD or a zero capacity). Not RT;
// GeneratorData's constructor calls it, and so does whoever changes the schedule afterwards.
void reserve_qp_recording(const GeneratorModel& model, GeneratorData& data);

// Writes the recorded QPs (not RT). Returns how many were written.
std::size_t write_recorded_qps(const GeneratorModel& model, const GeneratorData& data,
                               const std::string& path, const std::string& comment);

}  // namespace moth::control::humanoid
