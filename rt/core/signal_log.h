#pragma once
// Named per-cycle signals for log.csv and publication.
//
// At configure time each task registers the signals it writes (name with unit, e.g.
// "f_s_x_N") and keeps the returned slot pointer. Each cycle the task writes its slots; the
// executive copies the whole row into a lock-free ring, and the non-RT side writes it out.
// Names are resolved to slots once, so the cycle never looks anything up by name.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace moth::rt {

inline constexpr std::size_t kMaxSignals = 160;

// One cycle's values. Trivially copyable, so it can travel through SpscRing.
struct SignalRow {
  std::uint64_t cycle{};
  double time_s{};
  double values[kMaxSignals]{};
};

class SignalRegistry {
 public:
  // Registers a signal and returns its slot in the current row. Throws std::invalid_argument on
  // a duplicate name or when kMaxSignals are in use. Configure time only.
  double* add(const std::string& name);

  [[nodiscard]] std::size_t size() const noexcept { return names_.size(); }
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  // Index of a signal by name, -1 if none (non-RT convenience).
  [[nodiscard]] int index_of(const std::string& name) const noexcept;

  [[nodiscard]] SignalRow& current_row() noexcept { return row_; }
  [[nodiscard]] const SignalRow& current_row() const noexcept { return row_; }

 private:
  std::vector<std::string> names_;
  SignalRow row_{};
};

}  // namespace moth::rt
