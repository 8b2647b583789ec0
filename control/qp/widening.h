#pragma once
// How infeasible a QP is, in the units of its bounds: the least t >= 0 such that some x meets
// the equalities and rows with lb - t <= x <= ub + t. Where find_conflict (conflict.h) names
// *which* constraints cannot hold together, this says *how far apart* they are, and, with a
// group of constraints left out, how much of that the group causes. Offline (allocates): what
// `moth qp conflicts --widen` runs on a dump.
#include <vector>

#include "control/qp/instance.h"
#include "control/qp/problem.h"

namespace moth::control::qp {

// Which constraints take part; an empty vector keeps every constraint of that kind. A bound
// left out leaves its variable free (it is not widened either).
struct ConstraintMask {
  std::vector<bool> eq_kept;     // m_eq
  std::vector<bool> row_kept;    // m_in
  std::vector<bool> bound_kept;  // n
};

struct WideningReport {
  // kOptimal: `widening` holds t; kInfeasible: no widening of the bounds helps (the kept
  // equalities and rows conflict among themselves); other: the solver could not decide.
  QpStatus status{QpStatus::kInvalidInput};
  double widening{};  // t, in the bounds' units (0: feasible as it is)
};

// Solved as the QP min 1/2 t^2 + eps/2 |x|^2 over (x, t), eps = 1e-9 relative to t's weight (the
// x term only makes the QP strictly convex), so t over-estimates by at most about eps |x|^2; an
// instance feasible as it is (tested first, with t fixed at 0) gives exactly 0. kInvalidInput:
// no bounds (nothing to widen), a mask of the wrong size, NaN bounds, crossed row sides.
WideningReport bound_widening(const QpInstance& problem, const ConstraintMask& mask = {},
                              const QpSettings& settings = {});

}  // namespace moth::control::qp
