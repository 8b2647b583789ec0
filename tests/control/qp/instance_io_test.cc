// The dump format: bit-exact round trip, "same" matrices, clear errors with line numbers,
// the recorder, and the replay behind `moth qp bench`.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "control/qp/instance.h"
#include "control/qp/random_qp.h"
#include "control/qp/replay.h"
#include "control/qp/solver.h"

namespace moth::control::qp {
namespace {

std::string temp_path(const char* name) {
  return std::string(MOTH_BINARY_DIR) + "/control_qp_" + name;
}

TEST(QpDump, RoundTripIsBitExactAndMarksRepeatedMatrices) {
  RandomQpShape shape;
  shape.n = 12;
  shape.m_eq = 2;
  shape.m_in = 9;
  shape.fixed_hessian = true;
  shape.fixed_constraints = true;
  std::vector<QpInstance> out = random_qp_instances(shape, 5, 4);
  out[1].lb_A[0] = -kInf;  // an infinite side survives the trip
  const std::string path = temp_path("roundtrip.qpd");
  write_dump(path, out, "round trip\nsecond comment line");
  const std::vector<QpInstance> in = read_dump(path);
  ASSERT_EQ(in.size(), out.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    EXPECT_EQ(in[k].H, out[k].H);
    EXPECT_EQ(in[k].g, out[k].g);
    EXPECT_EQ(in[k].A_eq, out[k].A_eq);
    EXPECT_EQ(in[k].b_eq, out[k].b_eq);
    EXPECT_EQ(in[k].A, out[k].A);
    EXPECT_EQ(in[k].lb_A, out[k].lb_A);
    EXPECT_EQ(in[k].ub_A, out[k].ub_A);
    EXPECT_EQ(in[k].lb, out[k].lb);
    EXPECT_EQ(in[k].ub, out[k].ub);
    EXPECT_EQ(in[k].x, out[k].x);
    EXPECT_EQ(in[k].active, out[k].active);
    EXPECT_EQ(in[k].status, out[k].status);
    EXPECT_EQ(in[k].iterations, out[k].iterations);
    EXPECT_EQ(in[k].objective, out[k].objective);
    EXPECT_EQ(in[k].hessian_same_as_previous, k > 0);
    EXPECT_EQ(in[k].constraints_same_as_previous, k > 0);
  }
  std::remove(path.c_str());
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)read_dump(in, "t.qpd");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(QpDump, MalformedInputNamesTheLineAndWhatWasExpected) {
  const std::string head = "moth-qp-dump 1\ninstance 0\ndims 2 0 1 0\nH\n1 0\n0 1\n";
  EXPECT_EQ(error_of("moth-qp-dump 2\n"), "t.qpd:1: unsupported dump version");
  EXPECT_EQ(error_of("hello\n"), "t.qpd:1: expected the header 'moth-qp-dump 1'");
  EXPECT_EQ(error_of(head + "g 1\n"), "t.qpd:7: 'g' needs 2 numbers, found 1");
  EXPECT_EQ(error_of(head + "g 1 x2\n"), "t.qpd:7: expected a number, found 'x2' (token 3)");
  EXPECT_EQ(error_of("moth-qp-dump 1\ninstance 0\ndims 2 0 1 0\nH\n1 0\n"),
            "t.qpd:5: expected a matrix row, found the end of the file");
  EXPECT_EQ(error_of("moth-qp-dump 1\ninstance 0\ndims 2 0 1 0\nH same\n"),
            "t.qpd:4: 'H same' in the first instance");
  const std::string body = head + "g 1 2\nA_eq\nb_eq\nA\n1 1\nlb_A 0\nub_A inf\n";
  EXPECT_EQ(error_of(body + "solution great 1 0\n"), "t.qpd:14: unknown status 'great'");
  EXPECT_EQ(error_of(body + "stop\n"), "t.qpd:14: expected 'end', found 'stop'");
  EXPECT_EQ(error_of(body + "end\n"), "no error");
}

TEST(QpDump, RecorderWritesWhatTheLoopSolved) {
  RandomQpShape shape;
  shape.n = 8;
  shape.m_in = 6;
  const RandomQpSequence seq(shape, 5);
  QpSolver solver;
  solver.reserve(8, 0, 6);
  QpResult r;
  r.reserve(8, 0, 6);
  QpRecorder recorder;
  recorder.reserve(8, 0, 6, true, 3);
  QpInstance q;
  Eigen::VectorXd x_star;
  std::vector<std::int8_t> active_star;
  for (int k = 0; k < 4; ++k) {
    seq.make(k, q, x_star, active_star);
    ASSERT_EQ(solver.solve(q.view(), QpSettings{}, r), QpStatus::kOptimal);
    EXPECT_EQ(recorder.record(q.view(), r), k < 3);  // full after 3
  }
  const std::string path = temp_path("recorder.qpd");
  recorder.write(path, "recorder");
  const auto in = read_dump(path);
  ASSERT_EQ(in.size(), 3u);
  seq.make(2, q, x_star, active_star);
  EXPECT_EQ(in[2].g, q.g);
  EXPECT_LT((in[2].x - x_star).lpNorm<Eigen::Infinity>(), 1e-9);
  std::remove(path.c_str());
}

TEST(QpReplay, ReproducesTheRecordedSolutionsColdAndWarm) {
  RandomQpShape shape;
  shape.n = 20;
  shape.m_eq = 2;
  shape.m_in = 25;
  const std::vector<QpInstance> instances = random_qp_instances(shape, 40, 6);
  for (const bool warm : {false, true}) {
    ReplayOptions o;
    o.warm = warm;
    o.repeat = 2;
    const ReplayReport report = replay(instances, o);
    EXPECT_EQ(report.solves, 80);
    EXPECT_EQ(report.compared, 40);
    EXPECT_EQ(report.failures, 0);
    EXPECT_EQ(report.status_mismatches, 0);
    // Cold replays repeat moth's own arithmetic exactly; warm ones reach the same active set
    // through other factors: round-off only.
    EXPECT_LE(report.max_deviation, warm ? 1e-10 : 0.0);
    EXPECT_GT(report.median_us, 0.0);
    EXPECT_LE(report.median_us, report.p99_us);
    EXPECT_LE(report.p99_us, report.max_us);
    if (warm) {
      EXPECT_LT(report.iterations_mean, 5.0);
    }
  }
  EXPECT_NE(format_report(replay(instances, ReplayOptions{}), "t").find("max |x - x_recorded|"),
            std::string::npos);
}

}  // namespace
}  // namespace moth::control::qp
