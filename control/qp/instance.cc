#include "control/qp/instance.h"

#include <charconv>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace moth::control::qp {

void QpInstance::resize(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in, bool has_bounds) {
  H.setZero(n, n);
  g.setZero(n);
  A_eq.setZero(m_eq, n);
  b_eq.setZero(m_eq);
  A.setZero(m_in, n);
  lb_A.setConstant(m_in, -kInf);
  ub_A.setConstant(m_in, kInf);
  lb.setConstant(has_bounds ? n : 0, -kInf);
  ub.setConstant(has_bounds ? n : 0, kInf);
  x.setZero(n);
  active.assign(static_cast<std::size_t>(m_in + n), 0);
}

// ---------------------------------------------------------------------------------------------
// Writer. Numbers use std::to_chars' shortest round-trip form, so a dump reads back bit-exact.

namespace {

void put(std::ostream& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, res.ptr - buf);
}

void put_vector(std::ostream& out, const char* key, const Eigen::VectorXd& v) {
  out << key;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out << ' ';
    put(out, v[i]);
  }
  out << '\n';
}

void put_matrix(std::ostream& out, const char* key, const Eigen::MatrixXd& M, bool same) {
  out << key << (same ? " same\n" : "\n");
  if (same) return;
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      if (c > 0) out << ' ';
      put(out, M(r, c));
    }
    out << '\n';
  }
}

bool same_matrix(const QpInstance* previous, const Eigen::MatrixXd QpInstance::*field,
                 const QpInstance& current) {
  if (previous == nullptr) return false;
  const Eigen::MatrixXd& a = previous->*field;
  const Eigen::MatrixXd& b = current.*field;
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

}  // namespace

void write_dump_header(std::ostream& out, const std::string& comment) {
  out << "moth-qp-dump 1\n";
  std::istringstream lines(comment);
  std::string line;
  while (std::getline(lines, line)) out << "# " << line << '\n';
}

void write_instance(std::ostream& out, const QpInstance& q, int index, const QpInstance* previous) {
  out << "instance " << index << '\n';
  out << "dims " << q.n() << ' ' << q.m_eq() << ' ' << q.m_in() << ' ' << (q.lb.size() != 0 ? 1 : 0)
      << '\n';
  put_matrix(out, "H", q.H, same_matrix(previous, &QpInstance::H, q));
  put_vector(out, "g", q.g);
  put_matrix(out, "A_eq", q.A_eq, same_matrix(previous, &QpInstance::A_eq, q));
  put_vector(out, "b_eq", q.b_eq);
  put_matrix(out, "A", q.A, same_matrix(previous, &QpInstance::A, q));
  put_vector(out, "lb_A", q.lb_A);
  put_vector(out, "ub_A", q.ub_A);
  if (q.lb.size() != 0) {
    put_vector(out, "lb", q.lb);
    put_vector(out, "ub", q.ub);
  }
  if (q.has_solution) {
    out << "solution " << to_string(q.status) << ' ' << q.iterations << ' ';
    put(out, q.objective);
    out << '\n';
    put_vector(out, "x", q.x);
    out << "active";
    for (const std::int8_t a : q.active) out << ' ' << static_cast<int>(a);
    out << '\n';
  }
  out << "end\n";
}

void write_dump(const std::string& path, const std::vector<QpInstance>& instances,
                const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  write_dump_header(out, comment);
  for (std::size_t k = 0; k < instances.size(); ++k) {
    write_instance(out, instances[k], static_cast<int>(k), k > 0 ? &instances[k - 1] : nullptr);
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

// ---------------------------------------------------------------------------------------------
// Reader.

namespace {

class LineReader {
 public:
  LineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  // Next non-blank, non-comment line split into tokens; false at end of input.
  bool next() {
    while (std::getline(in_, line_)) {
      ++number_;
      tokens_.clear();
      std::size_t i = 0;
      while (i < line_.size()) {
        while (i < line_.size() && std::isspace(static_cast<unsigned char>(line_[i]))) ++i;
        const std::size_t start = i;
        while (i < line_.size() && !std::isspace(static_cast<unsigned char>(line_[i]))) ++i;
        if (i > start) tokens_.emplace_back(line_.data() + start, i - start);
      }
      if (!tokens_.empty() && tokens_[0][0] != '#') return true;
    }
    tokens_.clear();
    return false;
  }
  void require_next(const char* what) {
    if (!next()) fail_at_end(what);
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw std::runtime_error(name_ + ":" + std::to_string(number_) + ": " + message);
  }
  [[noreturn]] void fail_at_end(const char* what) const {
    throw std::runtime_error(name_ + ":" + std::to_string(number_) + ": expected " + what +
                             ", found the end of the file");
  }

  double number(std::size_t k) const {
    const std::string_view t = tokens_[k];
    double v = 0.0;
    const char* first = t.data();
    if (!t.empty() && t[0] == '+') ++first;
    const auto res = std::from_chars(first, t.data() + t.size(), v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) {
      fail("expected a number, found '" + std::string(t) + "' (token " + std::to_string(k + 1) +
           ")");
    }
    return v;
  }
  long integer(std::size_t k) const {
    const std::string_view t = tokens_[k];
    long v = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) {
      fail("expected an integer, found '" + std::string(t) + "'");
    }
    return v;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  bool is(const char* key) const { return !tokens_.empty() && tokens_[0] == key; }
  void expect_key(const char* key) const {
    if (!is(key)) {
      fail(std::string("expected '") + key + "', found '" + std::string(tokens_[0]) + "'");
    }
  }

 private:
  std::istream& in_;
  std::string name_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  int number_{};
};

void read_vector(LineReader& r, const char* key, Eigen::VectorXd& v) {
  r.require_next(key);
  r.expect_key(key);
  const auto expected = static_cast<std::size_t>(v.size());
  if (r.tokens().size() - 1 != expected) {
    r.fail(std::string("'") + key + "' needs " + std::to_string(expected) + " numbers, found " +
           std::to_string(r.tokens().size() - 1));
  }
  for (std::size_t k = 0; k < expected; ++k) v[static_cast<Eigen::Index>(k)] = r.number(k + 1);
}

// Returns true when the matrix was given as "same".
bool read_matrix(LineReader& r, const char* key, Eigen::MatrixXd& M, const QpInstance* previous,
                 const Eigen::MatrixXd QpInstance::*field) {
  r.require_next(key);
  r.expect_key(key);
  if (r.tokens().size() == 2 && r.tokens()[1] == "same") {
    if (previous == nullptr) r.fail(std::string("'") + key + " same' in the first instance");
    const Eigen::MatrixXd& prev = previous->*field;
    if (prev.rows() != M.rows() || prev.cols() != M.cols()) {
      r.fail(std::string("'") + key + " same' but the previous instance's " + key + " is " +
             std::to_string(prev.rows()) + "x" + std::to_string(prev.cols()));
    }
    M = prev;
    return true;
  }
  if (r.tokens().size() != 1) r.fail(std::string("expected '") + key + "' or '" + key + " same'");
  for (Eigen::Index row = 0; row < M.rows(); ++row) {
    r.require_next("a matrix row");
    if (static_cast<Eigen::Index>(r.tokens().size()) != M.cols()) {
      r.fail(std::string(key) + " row " + std::to_string(row) + " needs " +
             std::to_string(M.cols()) + " numbers, found " + std::to_string(r.tokens().size()));
    }
    for (Eigen::Index c = 0; c < M.cols(); ++c) M(row, c) = r.number(static_cast<std::size_t>(c));
  }
  return false;
}

QpStatus parse_status(const LineReader& r, std::string_view name) {
  for (const QpStatus s :
       {QpStatus::kOptimal, QpStatus::kInfeasible, QpStatus::kIterationLimit,
        QpStatus::kNumericallySingular, QpStatus::kNonConvex, QpStatus::kInvalidInput}) {
    if (name == to_string(s)) return s;
  }
  r.fail("unknown status '" + std::string(name) + "'");
}

}  // namespace

std::vector<QpInstance> read_dump(std::istream& in, const std::string& name) {
  LineReader r(in, name);
  if (!r.next() || !r.is("moth-qp-dump")) {
    r.fail("expected the header 'moth-qp-dump 1'");
  }
  if (r.tokens().size() != 2 || r.tokens()[1] != "1") r.fail("unsupported dump version");
  std::vector<QpInstance> out;
  while (r.next()) {
    r.expect_key("instance");
    r.require_next("dims");
    r.expect_key("dims");
    if (r.tokens().size() != 5) r.fail("'dims' needs n m_eq m_in bounds(0|1)");
    const long n = r.integer(1), m_eq = r.integer(2), m_in = r.integer(3), b = r.integer(4);
    if (n <= 0 || m_eq < 0 || m_in < 0 || (b != 0 && b != 1)) {
      r.fail("'dims' needs n > 0, m_eq ≥ 0, m_in ≥ 0 and bounds 0 or 1");
    }
    const QpInstance* prev = out.empty() ? nullptr : &out.back();
    QpInstance q;
    q.resize(n, m_eq, m_in, b == 1);
    q.hessian_same_as_previous = read_matrix(r, "H", q.H, prev, &QpInstance::H);
    read_vector(r, "g", q.g);
    const bool eq_same = read_matrix(r, "A_eq", q.A_eq, prev, &QpInstance::A_eq);
    read_vector(r, "b_eq", q.b_eq);
    const bool in_same = read_matrix(r, "A", q.A, prev, &QpInstance::A);
    q.constraints_same_as_previous = eq_same && in_same;
    read_vector(r, "lb_A", q.lb_A);
    read_vector(r, "ub_A", q.ub_A);
    if (b == 1) {
      read_vector(r, "lb", q.lb);
      read_vector(r, "ub", q.ub);
    }
    r.require_next("'solution' or 'end'");
    if (r.is("solution")) {
      if (r.tokens().size() != 4) r.fail("'solution' needs: status iterations objective");
      q.has_solution = true;
      q.status = parse_status(r, r.tokens()[1]);
      q.iterations = static_cast<int>(r.integer(2));
      q.objective = r.number(3);
      read_vector(r, "x", q.x);
      r.require_next("active");
      r.expect_key("active");
      if (r.tokens().size() - 1 != q.active.size()) {
        r.fail("'active' needs m_in + n = " + std::to_string(q.active.size()) + " entries, found " +
               std::to_string(r.tokens().size() - 1));
      }
      for (std::size_t k = 0; k < q.active.size(); ++k) {
        const long a = r.integer(k + 1);
        if (a < -1 || a > 1) r.fail("'active' entries are -1, 0 or 1");
        q.active[k] = static_cast<std::int8_t>(a);
      }
      r.require_next("end");
    }
    r.expect_key("end");
    out.push_back(std::move(q));
  }
  return out;
}

std::vector<QpInstance> read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  return read_dump(in, path);
}

// ---------------------------------------------------------------------------------------------

void QpRecorder::reserve(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in, bool has_bounds,
                         std::size_t capacity) {
  slots_.resize(capacity);
  for (QpInstance& s : slots_) s.resize(n, m_eq, m_in, has_bounds);
  size_ = 0;
}

bool QpRecorder::record(const QpProblemView& p, const QpResult& result) {
  if (size_ >= slots_.size()) return false;
  QpInstance& s = slots_[size_];
  if (s.n() != p.n() || s.m_eq() != p.m_eq() || s.m_in() != p.m_in() ||
      s.lb.size() != p.lb.size()) {
    return false;
  }
  // Same-size assignments: Eigen copies into the existing storage, no allocation.
  s.H = p.H;
  s.g = p.g;
  s.A_eq = p.A_eq;
  s.b_eq = p.b_eq;
  s.A = p.A;
  s.lb_A = p.lb_A;
  s.ub_A = p.ub_A;
  s.lb = p.lb;
  s.ub = p.ub;
  s.has_solution = true;
  s.status = result.status;
  s.iterations = result.iterations;
  s.objective = result.objective;
  s.x = result.x.head(p.n());
  std::copy_n(result.active.begin(), s.active.size(), s.active.begin());
  ++size_;
  return true;
}

void QpRecorder::write(const std::string& path, const std::string& comment) const {
  const std::vector<QpInstance> used(slots_.begin(),
                                     slots_.begin() + static_cast<std::ptrdiff_t>(size_));
  write_dump(path, used, comment);
}

}  // namespace moth::control::qp
