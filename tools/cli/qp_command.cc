// moth qp bench FILE [--warm|--cold] [--repeat R]
// moth qp dump SCENARIO ... (qp_dump_command.cc)
// moth qp conflicts FILE ... (qp_conflicts_command.cc)
// moth qp random --n N --meq E --min M [--active-fraction F] [--count K] [--seed S] --out FILE
// The dump format is specified in control/qp/README.md.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "control/qp/random_qp.h"
#include "control/qp/replay.h"
#include "tools/cli/commands.h"

namespace moth::cli {

namespace {

struct QpBenchOptions {
  std::string file;
  bool warm{false};
  bool cold{false};
  int repeat{1};
};

struct QpRandomOptions {
  control::qp::RandomQpShape shape;
  bool no_bounds{false};
  int count{100};
  std::uint64_t seed{1};
  std::string out;
};

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "moth qp: %s\n", message.c_str());
  throw CLI::RuntimeError(1);
}

void run_bench(const QpBenchOptions& o) {
  std::vector<control::qp::QpInstance> instances;
  try {
    instances = control::qp::read_dump(o.file);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  if (instances.empty()) fail(o.file + ": the dump holds no instance");
  control::qp::ReplayOptions options;
  options.warm = !o.cold;
  options.repeat = o.repeat;
  const control::qp::ReplayReport report = control::qp::replay(instances, options);
  const std::string title =
      o.file + (options.warm ? " (warm start from the previous instance)" : " (cold starts)");
  std::fputs(control::qp::format_report(report, title).c_str(), stdout);
}

void run_random(const QpRandomOptions& o) {
  control::qp::RandomQpShape shape = o.shape;
  shape.bounds = !o.no_bounds;
  if (shape.n <= 0 || shape.m_eq < 0 || shape.m_in < 0 || shape.m_eq > shape.n) {
    fail("--n must be positive and 0 <= --meq <= --n, --min >= 0");
  }
  if (!(shape.active_fraction >= 0.0 && shape.active_fraction <= 1.0)) {
    fail("--active-fraction must lie in [0, 1], got " + std::to_string(shape.active_fraction));
  }
  if (o.count <= 0) fail("--count must be positive");
  if (!(shape.condition >= 1.0)) fail("--cond must be >= 1");
  const auto instances = control::qp::random_qp_instances(shape, o.count, o.seed);
  int optimal = 0;
  for (const auto& q : instances) optimal += q.status == control::qp::QpStatus::kOptimal;
  char comment[256];
  std::snprintf(comment, sizeof comment,
                "moth qp random --n %d --meq %d --min %d --active-fraction %g --count %d "
                "--seed %llu --cond %g%s%s",
                shape.n, shape.m_eq, shape.m_in, shape.active_fraction, o.count,
                static_cast<unsigned long long>(o.seed), shape.condition,
                o.no_bounds ? " --no-bounds" : "", shape.fixed_hessian ? " --fixed-h" : "");
  try {
    control::qp::write_dump(o.out, instances, comment);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  std::printf("wrote %d instances to %s (%d solved optimal by moth)\n", o.count, o.out.c_str(),
              optimal);
}

}  // namespace

void add_qp_command(CLI::App& app) {
  CLI::App* qp = app.add_subcommand("qp", "Dense QP solver: replay dumps, make random instances");
  qp->require_subcommand(1);
  add_qp_dump_command(*qp);
  add_qp_conflicts_command(*qp);

  auto bench_options = std::make_shared<QpBenchOptions>();
  CLI::App* bench = qp->add_subcommand(
      "bench",
      "Replay a QP dump; print median/p99/max solve time, iterations and the deviation "
      "from the recorded solutions");
  bench->add_option("FILE", bench_options->file, "QP dump (format: control/qp/README.md)")
      ->required();
  CLI::Option* warm = bench->add_flag("--warm", bench_options->warm,
                                      "Warm start from the previous instance (default)");
  bench->add_flag("--cold", bench_options->cold, "Cold start every instance")->excludes(warm);
  bench->add_option("--repeat", bench_options->repeat, "Passes over the dump (timings pooled)")
      ->check(CLI::PositiveNumber);
  bench->callback([bench_options] { run_bench(*bench_options); });

  auto random_options = std::make_shared<QpRandomOptions>();
  QpRandomOptions& r = *random_options;
  CLI::App* random = qp->add_subcommand(
      "random", "Write random strictly convex QPs (a slowly varying sequence) in the dump format");
  random->add_option("--n", r.shape.n, "Variables")->required();
  random->add_option("--meq", r.shape.m_eq, "Equality rows")->required();
  random->add_option("--min", r.shape.m_in, "General (two-sided) inequality rows")->required();
  random->add_option("--active-fraction", r.shape.active_fraction,
                     "Fraction of the general rows active at the optimum (bounds: a quarter)");
  random->add_option("--count", r.count, "Instances (ticks)");
  random->add_option("--seed", r.seed, "Random seed");
  random->add_option("--cond", r.shape.condition, "Condition number of H");
  random->add_flag("--no-bounds", r.no_bounds, "No simple bounds");
  random->add_flag("--fixed-h", r.shape.fixed_hessian, "Keep H and the constraint matrices fixed");
  random->add_option("--out", r.out, "Output file")->required();
  random->callback([random_options] {
    random_options->shape.fixed_constraints = random_options->shape.fixed_hessian;
    run_random(*random_options);
  });
}

}  // namespace moth::cli
