#pragma once
// The pieces of step() (generator.cc), one per file: the per-cycle terms from rbd (terms.cc),
// the QP's assembly (qp_assembly.cc) and the PD's least-squares solve (pd.cc).
#include "control/humanoid/generator.h"
#include "control/humanoid/joint_limits.h"

namespace moth::control::humanoid::detail {

// Free-floating dynamics, J_FtH of the hands and the other sole, p_r and p_ddot_d, the foot
// force maps. False if rbd met a non-finite state.
bool compute_terms(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in,
                   GeneratorOut& out);

// Fills H, J0, g, A_eq, b_eq, A, lb_A, ub_A, lb, ub for the QP variants.
void assemble_qp(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in);

// Eq. 4.16 on the state config.limit_state names (joint_limits.h).
void joint_bounds(const GeneratorModel& model, const GeneratorData& data, ConstVecRef phi,
                  VecRef lb, VecRef ub);

// After assemble_qp, when the exact QP failed: the QP with eq. 4.8 softened by a weighted slack
// (qp_relaxation.cc). Solves into data.result_relaxed and returns its status.
qp::QpStatus solve_relaxed_qp(const GeneratorModel& model, GeneratorData& data);

// phi_ddot of eq. 4.17 into out.phi_ddot.
void solve_pd(const GeneratorModel& model, GeneratorData& data, GeneratorOut& out);

}  // namespace moth::control::humanoid::detail
