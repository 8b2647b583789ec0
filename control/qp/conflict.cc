#include "control/qp/conflict.h"

#include <algorithm>
#include <cmath>

#include "control/qp/solver.h"

namespace moth::control::qp {
namespace {

enum class Answer : std::uint8_t { kFeasible, kInfeasible, kUnknown };

// Feasibility of a subset of the problem's constraint sides, with H = I and g = 0.
class SubsetTester {
 public:
  explicit SubsetTester(const QpInstance& p) : p_(p), n_(p.n()), m_eq_(p.m_eq()), m_in_(p.m_in()) {
    H_ = Eigen::MatrixXd::Identity(n_, n_);
    g_ = Eigen::VectorXd::Zero(n_);
    A_eq_.resize(m_eq_, n_);
    b_eq_.resize(m_eq_);
    lb_A_.resize(m_in_);
    ub_A_.resize(m_in_);
    if (p.lb.size() != 0) {
      lb_.resize(n_);
      ub_.resize(n_);
    }
    solver_.reserve(n_, m_eq_, m_in_);
    result_.reserve(n_, m_eq_, m_in_);
  }

  Answer test(const std::vector<ConstraintSide>& subset, const QpSettings& base) {
    int eq_rows = 0;
    lb_A_.setConstant(-kInf);
    ub_A_.setConstant(kInf);
    if (lb_.size() != 0) {
      lb_.setConstant(-kInf);
      ub_.setConstant(kInf);
    }
    for (const ConstraintSide& c : subset) {
      if (c.index < m_eq_) {
        A_eq_.row(eq_rows) = p_.A_eq.row(c.index);
        b_eq_[eq_rows] = p_.b_eq[c.index];
        ++eq_rows;
      } else if (c.index < m_eq_ + m_in_) {
        const int r = c.index - static_cast<int>(m_eq_);
        (c.side < 0 ? lb_A_[r] : ub_A_[r]) = c.side < 0 ? p_.lb_A[r] : p_.ub_A[r];
      } else {
        const int j = c.index - static_cast<int>(m_eq_ + m_in_);
        (c.side < 0 ? lb_[j] : ub_[j]) = c.side < 0 ? p_.lb[j] : p_.ub[j];
      }
    }
    QpSettings settings = base;
    settings.warm_start = WarmStart::kCold;
    settings.hessian_unchanged = false;
    settings.constraints_unchanged = false;
    const QpProblemView view(H_, g_, A_eq_.topRows(eq_rows), b_eq_.head(eq_rows), p_.A, lb_A_,
                             ub_A_, lb_, ub_);
    ++solves;
    switch (solver_.solve(view, settings, result_)) {
      case QpStatus::kOptimal:
        return Answer::kFeasible;
      case QpStatus::kInfeasible:
        return Answer::kInfeasible;
      default:
        return Answer::kUnknown;
    }
  }

  // The certificate of the last (infeasible) test, as constraint sides.
  [[nodiscard]] std::vector<ConstraintSide> certificate(
      const std::vector<ConstraintSide>& tested) const {
    // The test's equality rows were renumbered (only the subset's); map them back.
    std::vector<int> eq_index;
    for (const ConstraintSide& c : tested) {
      if (c.index < m_eq_) eq_index.push_back(c.index);
    }
    const int eq_rows = static_cast<int>(eq_index.size());
    std::vector<ConstraintSide> out;
    for (int k = 0; k < result_.certificate_size; ++k) {
      const QpCertificateEntry& e = result_.certificate[static_cast<std::size_t>(k)];
      if (e.weight == 0.0) continue;
      if (e.index < eq_rows) {
        out.push_back({eq_index[static_cast<std::size_t>(e.index)], 0});
      } else {
        out.push_back({e.index - eq_rows + static_cast<int>(m_eq_), e.side});
      }
    }
    return out;
  }

  int solves{};

 private:
  const QpInstance& p_;
  Eigen::Index n_, m_eq_, m_in_;
  Eigen::MatrixXd H_, A_eq_;
  Eigen::VectorXd g_, b_eq_, lb_A_, ub_A_, lb_, ub_;
  QpSolver solver_;
  QpResult result_;
};

std::vector<ConstraintSide> every_side(const QpInstance& p) {
  std::vector<ConstraintSide> all;
  const int m_eq = static_cast<int>(p.m_eq());
  const int m_in = static_cast<int>(p.m_in());
  for (int i = 0; i < m_eq; ++i) all.push_back({i, 0});
  for (int r = 0; r < m_in; ++r) {
    if (std::isfinite(p.lb_A[r])) all.push_back({m_eq + r, -1});
    if (std::isfinite(p.ub_A[r])) all.push_back({m_eq + r, 1});
  }
  for (Eigen::Index j = 0; j < p.lb.size(); ++j) {
    if (std::isfinite(p.lb[j])) all.push_back({m_eq + m_in + static_cast<int>(j), -1});
    if (std::isfinite(p.ub[j])) all.push_back({m_eq + m_in + static_cast<int>(j), 1});
  }
  return all;
}

void sort_members(std::vector<ConstraintSide>& s) {
  std::sort(s.begin(), s.end(), [](const ConstraintSide& a, const ConstraintSide& b) {
    return a.index != b.index ? a.index < b.index : a.side < b.side;
  });
  s.erase(std::unique(s.begin(), s.end()), s.end());
}

}  // namespace

ConflictReport find_conflict(const QpInstance& problem, const QpSettings& settings) {
  ConflictReport report;
  SubsetTester tester(problem);
  const std::vector<ConstraintSide> all = every_side(problem);
  const Answer whole = tester.test(all, settings);
  if (whole != Answer::kInfeasible) {
    report.status =
        whole == Answer::kFeasible ? ConflictStatus::kFeasible : ConflictStatus::kUndetermined;
    report.solves = tester.solves;
    return report;
  }
  // Start from the certificate's support (usually a few dozen sides), if it is infeasible on
  // its own; otherwise from everything.
  std::vector<ConstraintSide> set = tester.certificate(all);
  sort_members(set);
  if (set.empty() || tester.test(set, settings) != Answer::kInfeasible) set = all;

  bool undetermined = false;
  for (std::size_t k = 0; k < set.size();) {
    std::vector<ConstraintSide> without = set;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(k));
    const Answer a = tester.test(without, settings);
    if (a == Answer::kInfeasible) {
      set = std::move(without);  // not needed: drop it, test the next one in its place
    } else {
      undetermined = undetermined || a == Answer::kUnknown;
      ++k;  // needed (or undecidable without it): keep
    }
  }
  report.members = std::move(set);
  report.status = undetermined ? ConflictStatus::kUndetermined : ConflictStatus::kFound;
  report.solves = tester.solves;
  return report;
}

std::string describe(const ConstraintSide& member, int m_eq, int m_in) {
  const char* side = member.side < 0 ? " lower" : " upper";
  if (member.index < m_eq) return "eq " + std::to_string(member.index);
  if (member.index < m_eq + m_in) return "row " + std::to_string(member.index - m_eq) + side;
  return "bound " + std::to_string(member.index - m_eq - m_in) + side;
}

}  // namespace moth::control::qp
