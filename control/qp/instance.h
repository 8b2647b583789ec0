#pragma once
// QpInstance: an owning copy of one QP (and optionally moth's solution of it), the plain-text
// dump format that stores sequences of them (specified in README.md, "Dump format"), and a
// recorder that copies the problems a real-time caller solves into preallocated slots.
#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "control/qp/problem.h"

namespace moth::control::qp {

struct QpInstance {
  // Sizes every field (bounds of size n when has_bounds, else empty); contents are zero/±inf.
  void resize(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in, bool has_bounds);
  [[nodiscard]] QpProblemView view() const {
    return QpProblemView(H, g, A_eq, b_eq, A, lb_A, ub_A, lb, ub);
  }
  [[nodiscard]] Eigen::Index n() const { return H.rows(); }
  [[nodiscard]] Eigen::Index m_eq() const { return A_eq.rows(); }
  [[nodiscard]] Eigen::Index m_in() const { return A.rows(); }

  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A_eq;
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd A;
  Eigen::VectorXd lb_A, ub_A;
  Eigen::VectorXd lb, ub;  // empty: no bounds

  // Set by the reader when the dump said "same" (the matrix equals the previous instance's).
  bool hessian_same_as_previous{};
  bool constraints_same_as_previous{};  // A_eq and A both "same"

  // The recorded solution, if any.
  bool has_solution{};
  QpStatus status{QpStatus::kOptimal};
  int iterations{};
  double objective{};
  Eigen::VectorXd x;                // n
  std::vector<std::int8_t> active;  // m_in + n, as QpResult::active
};

// Writes the header line ("moth-qp-dump 1") and a comment.
void write_dump_header(std::ostream& out, const std::string& comment);
// Writes one instance. With `previous`, matrices equal to previous's are written as "same".
void write_instance(std::ostream& out, const QpInstance& instance, int index,
                    const QpInstance* previous);
// Reads a whole dump. Throws std::runtime_error "path:line: what was expected, what was found".
std::vector<QpInstance> read_dump(const std::string& path);
std::vector<QpInstance> read_dump(std::istream& in, const std::string& name);
// Writes a whole sequence ("same" wherever a matrix repeats).
void write_dump(const std::string& path, const std::vector<QpInstance>& instances,
                const std::string& comment);

// Records solved problems from an RT loop: record() copies into preallocated slots (no
// allocation once reserved, sizes must match), write() saves them later, outside the cycle.
class QpRecorder {
 public:
  void reserve(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in, bool has_bounds,
               std::size_t capacity);
  // Copies problem and result; returns false (and records nothing) when full or sizes differ.
  [[nodiscard]] bool record(const QpProblemView& problem, const QpResult& result);
  [[nodiscard]] std::size_t size() const { return size_; }
  void clear() { size_ = 0; }
  void write(const std::string& path, const std::string& comment) const;

 private:
  std::vector<QpInstance> slots_;
  std::size_t size_{};
};

}  // namespace moth::control::qp
