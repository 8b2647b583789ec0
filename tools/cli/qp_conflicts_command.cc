// moth qp conflicts FILE [--groups NAME=KIND:FIRST-LAST,...] [--list] [--widen]
// For every instance of a dump that is infeasible, an irreducible set of conflicting constraints
// (control/qp/conflict.h); then how often each constraint (or named group) took part. --widen:
// how far the bounds fall short (control/qp/widening.h), with everything and with each group
// left out. The row
// layout of the humanoid generators' dumps is in control/humanoid/README.md ("Feasibility").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/qp/conflict.h"
#include "control/qp/widening.h"
#include "tools/cli/command_errors.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

namespace qp = control::qp;

struct QpConflictsOptions {
  std::string file;
  std::string groups;
  bool list{false};
  bool widen{false};
};

// A named range of one constraint kind: eq, row or bound, indices first..last (inclusive).
struct Group {
  std::string name;
  std::string kind;
  int first{};
  int last{};
};

std::vector<Group> parse_groups(const std::string& spec) {
  std::vector<Group> groups;
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) continue;
    Group g;
    const auto eq = item.find('=');
    const auto colon = item.find(':', eq == std::string::npos ? 0 : eq);
    const auto dash = item.find('-', colon == std::string::npos ? 0 : colon);
    const std::string expected = "expected NAME=KIND:FIRST-LAST with KIND eq, row or bound";
    if (eq == std::string::npos || colon == std::string::npos || eq == 0) {
      throw std::invalid_argument("--groups: \"" + item + "\": " + expected);
    }
    g.name = item.substr(0, eq);
    g.kind = item.substr(eq + 1, colon - eq - 1);
    if (g.kind != "eq" && g.kind != "row" && g.kind != "bound") {
      throw std::invalid_argument("--groups: \"" + item + "\": kind \"" + g.kind + "\"; " +
                                  expected);
    }
    try {
      g.first = std::stoi(item.substr(colon + 1, dash - colon - 1));
      g.last = dash == std::string::npos ? g.first : std::stoi(item.substr(dash + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--groups: \"" + item + "\": " + expected);
    }
    if (g.first < 0 || g.last < g.first) {
      throw std::invalid_argument("--groups: \"" + item + "\": need 0 <= FIRST <= LAST");
    }
    groups.push_back(g);
  }
  return groups;
}

bool in_group(const Group& g, const qp::ConstraintSide& c, int m_eq, int m_in) {
  int index = c.index;
  const char* kind = "eq";
  if (c.index >= m_eq + m_in) {
    kind = "bound";
    index -= m_eq + m_in;
  } else if (c.index >= m_eq) {
    kind = "row";
    index -= m_eq;
  }
  return g.kind == kind && index >= g.first && index <= g.last;
}

// The instance's constraints with one group left out (an empty mask: everything); a range past
// the instance's size is cut to it, as in the tallies.
qp::ConstraintMask mask_without(const qp::QpInstance& p, const Group* g) {
  qp::ConstraintMask m;
  if (g == nullptr) return m;
  m.eq_kept.assign(static_cast<std::size_t>(p.m_eq()), true);
  m.row_kept.assign(static_cast<std::size_t>(p.m_in()), true);
  m.bound_kept.assign(static_cast<std::size_t>(p.n()), true);
  std::vector<bool>& kind = g->kind == "eq"    ? m.eq_kept
                            : g->kind == "row" ? m.row_kept
                                               : m.bound_kept;
  for (int i = g->first; i <= g->last && i < static_cast<int>(kind.size()); ++i) {
    kind[static_cast<std::size_t>(i)] = false;
  }
  return m;
}

// p-th percentile (nearest rank); inf counts as larger than any value. Needs a value.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

// Widening of the bounds each not-optimal instance needs, with everything and without each group.
void print_widening(const std::vector<qp::QpInstance>& instances,
                    const std::vector<Group>& groups) {
  std::vector<const Group*> cases = {nullptr};
  for (const Group& g : groups) cases.push_back(&g);
  std::printf(
      "  bound widening that makes an instance feasible (the bounds' units; p10 / p50 / p90 "
      "/ max over the instances not recorded optimal; inf: no widening helps):\n");
  for (const Group* g : cases) {
    std::vector<double> w;
    int undecided = 0;
    for (const qp::QpInstance& inst : instances) {
      if (inst.has_solution && inst.status == qp::QpStatus::kOptimal) continue;
      const qp::WideningReport r = qp::bound_widening(inst, mask_without(inst, g));
      if (r.status == qp::QpStatus::kOptimal) {
        w.push_back(r.widening);
      } else if (r.status == qp::QpStatus::kInfeasible) {
        w.push_back(std::numeric_limits<double>::infinity());
      } else {
        ++undecided;
      }
    }
    const std::string label = g == nullptr ? "every constraint" : "without " + g->name;
    if (w.empty()) {
      std::printf("    %-28s no instance decided\n", label.c_str());
      continue;
    }
    std::printf("    %-28s %10.4g / %10.4g / %10.4g / %10.4g", label.c_str(), percentile(w, 10),
                percentile(w, 50), percentile(w, 90), percentile(w, 100));
    if (undecided > 0) std::printf("  (%d undecided)", undecided);
    std::printf("\n");
  }
}

int run_conflicts(const QpConflictsOptions& o) {
  std::vector<Group> groups;
  try {
    groups = parse_groups(o.groups);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "moth qp conflicts: %s\n", e.what());
    return 2;  // bad input
  }
  const std::vector<qp::QpInstance> instances = qp::read_dump(o.file);
  if (instances.empty()) throw std::runtime_error(o.file + ": the dump holds no instance");
  int infeasible = 0, undetermined = 0, feasible = 0, optimal_skipped = 0;
  double members_total = 0.0;
  // Per constraint side, in index order (lower side before upper): its name and its count.
  std::map<int, std::pair<std::string, int>> by_member;
  std::vector<int> group_hits(groups.size(), 0);
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const qp::QpInstance& inst = instances[k];
    if (inst.has_solution && inst.status == qp::QpStatus::kOptimal) {
      ++optimal_skipped;
      continue;
    }
    const int m_eq = static_cast<int>(inst.m_eq());
    const int m_in = static_cast<int>(inst.m_in());
    const qp::ConflictReport r = qp::find_conflict(inst);
    if (r.status == qp::ConflictStatus::kFeasible) {
      ++feasible;
      if (o.list) std::printf("instance %zu: feasible\n", k);
      continue;
    }
    if (r.status == qp::ConflictStatus::kUndetermined) ++undetermined;
    if (r.members.empty()) continue;
    ++infeasible;
    members_total += static_cast<double>(r.members.size());
    std::string line;
    for (const qp::ConstraintSide& c : r.members) {
      const std::string name = qp::describe(c, m_eq, m_in);
      auto& [member_name, count] = by_member[2 * c.index + (c.side > 0 ? 1 : 0)];
      member_name = name;
      ++count;
      line += (line.empty() ? "" : ", ") + name;
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (const qp::ConstraintSide& c : r.members) {
        if (in_group(groups[g], c, m_eq, m_in)) {
          ++group_hits[g];
          break;
        }
      }
    }
    if (o.list) {
      std::printf("instance %zu: %zu constraints%s: %s\n", k, r.members.size(),
                  r.status == qp::ConflictStatus::kUndetermined ? " (not proven irreducible)" : "",
                  line.c_str());
    }
  }
  std::printf("%s: %zu instances, %d recorded optimal (skipped), %d with a conflict, %d feasible\n",
              o.file.c_str(), instances.size(), optimal_skipped, infeasible, feasible);
  if (undetermined > 0) {
    std::printf("  %d conflicts not proven irreducible (the solver could not decide a subset)\n",
                undetermined);
  }
  if (infeasible == 0) return 0;
  if (o.widen) print_widening(instances, groups);
  std::printf("  constraints per conflict: mean %.1f\n", members_total / infeasible);
  if (!groups.empty()) {
    std::printf("  share of the conflicts each group takes part in:\n");
    for (std::size_t g = 0; g < groups.size(); ++g) {
      std::printf("    %-24s %s %d-%d  %5.1f %%\n", groups[g].name.c_str(), groups[g].kind.c_str(),
                  groups[g].first, groups[g].last, 100.0 * group_hits[g] / infeasible);
    }
  }
  std::printf("  share of the conflicts each constraint takes part in:\n");
  for (const auto& [order, member] : by_member) {
    std::printf("    %-18s %5.1f %%\n", member.first.c_str(), 100.0 * member.second / infeasible);
  }
  return 0;
}

}  // namespace

void add_qp_conflicts_command(CLI::App& qp_app) {
  auto options = std::make_shared<QpConflictsOptions>();
  CLI::App* cmd = qp_app.add_subcommand(
      "conflicts",
      "For each infeasible instance of a QP dump, an irreducible set of conflicting constraints; "
      "then how often each constraint took part");
  cmd->add_option("FILE", options->file, "QP dump (format: control/qp/README.md)")->required();
  cmd->add_option("--groups", options->groups,
                  "Named ranges to tally, NAME=KIND:FIRST-LAST,... (KIND eq, row or bound; "
                  "indices 0-based within the kind)");
  cmd->add_flag("--list", options->list, "Print each instance's conflict");
  cmd->add_flag("--widen", options->widen,
                "Also how far the bounds fall short, with every constraint and with each group "
                "left out");
  cmd->callback(
      [options] { run_reporting_errors("qp conflicts", [&] { return run_conflicts(*options); }); });
}

}  // namespace moth::cli
