#pragma once
// Which constraints of an infeasible QP conflict: an irreducible infeasible subset (IIS), found by
// the deletion filter (Chinneck) started from the solver's Farkas certificate. Every member is
// needed: drop any one and the rest admit a point. Offline (allocates): what `moth qp conflicts`
// runs on a dump, to say which rows of a generator's QP make it infeasible.
#include <cstdint>
#include <string>
#include <vector>

#include "control/qp/instance.h"
#include "control/qp/problem.h"

namespace moth::control::qp {

// One side of one constraint, in the unified indexing of problem.h: [0, m_eq) equality rows,
// [m_eq, m_eq + m_in) general rows, then the n bounds; side -1 lower, +1 upper, 0 equality.
struct ConstraintSide {
  int index{};
  int side{};
  friend bool operator==(const ConstraintSide&, const ConstraintSide&) = default;
};

enum class ConflictStatus : std::uint8_t {
  kFeasible,      // the constraints admit a point: no conflict
  kFound,         // `members` is an irreducible infeasible subset
  kUndetermined,  // the solver could not decide (iteration limit, numerics) on some subset
};

struct ConflictReport {
  ConflictStatus status{ConflictStatus::kUndetermined};
  std::vector<ConstraintSide> members;  // sorted by index; empty unless kFound
  int solves{};                         // feasibility solves the filter ran
};

// Only the constraints of `problem` matter (its H and g are replaced by I and 0: feasibility
// does not depend on the objective).
ConflictReport find_conflict(const QpInstance& problem, const QpSettings& settings = {});

// "eq 3", "row 5 lower", "bound 12 upper": a member in the problem's own terms.
std::string describe(const ConstraintSide& member, int m_eq, int m_in);

}  // namespace moth::control::qp
