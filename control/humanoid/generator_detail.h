#pragma once
// The pieces of step() (generator.cc), one per file: the per-cycle terms from rbd (terms.cc),
// the QP's assembly (qp_assembly.cc) and the PD's least-squares solve (pd.cc).
#include "control/humanoid/generator.h"

namespace moth::control::humanoid::detail {

// Free-floating dynamics, J_FtH of the hands and the other sole, p_r and p_ddot_d, the foot
// force maps. False if rbd met a non-finite state.
bool compute_terms(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in,
                   GeneratorOut& out);

// Fills H, J0, g, A_eq, b_eq, A, lb_A, ub_A, lb, ub for the QP variants.
void assemble_qp(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in);

// phi_ddot of eq. 4.17 into out.phi_ddot.
void solve_pd(const GeneratorModel& model, GeneratorData& data, GeneratorOut& out);

}  // namespace moth::control::humanoid::detail
