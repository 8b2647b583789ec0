#pragma once
// Named per-cycle signals for log.csv and publication.
//
// At configure time each task registers the signals it writes (name with unit, e.g.
// "f_s_x_N") and keeps the returned slot pointer. Each cycle the task writes its slots; the
// executive copies the whole row into every row consumer's ring (row_fanout.h), and the non-RT
// side writes it out. Names are resolved to slots once, so the cycle never looks anything up by
// name.
//
// The number of signals is known only once every task has configured, so the row is not a
// fixed-size array: slots live in chunks of kChunkValues doubles, allocated as signals are
// registered. A chunk never moves, so a slot pointer handed out stays valid while later tasks
// register more; copying a row is one memcpy per chunk. The executive freezes the registry
// after configure(), and the row width is size() from then on.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace moth::rt {

// One logged row as a consumer sees it: a view into that consumer's ring slot, valid until the
// consumer releases the slot (RowConsumer::pop()).
struct RowView {
  std::uint64_t cycle{};
  double time_s{};
  std::span<const double> values;  // SignalRegistry::names() order
};

// An owned copy of a logged row (non-RT: the copy allocates).
struct SignalRow {
  std::uint64_t cycle{};
  double time_s{};
  std::vector<double> values;

  static SignalRow copy_of(const RowView& view) {
    return {view.cycle, view.time_s, std::vector<double>(view.values.begin(), view.values.end())};
  }
};

class SignalRegistry {
 public:
  static constexpr std::size_t kChunkValues = 256;  // 2 KiB per chunk

  // Registers a signal and returns its slot (0 until written). Throws std::invalid_argument on a
  // duplicate name, std::logic_error once frozen. Configure time only.
  double* add(const std::string& name);

  [[nodiscard]] std::size_t size() const noexcept { return names_.size(); }
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  // Index of a signal by name, -1 if none (non-RT convenience).
  [[nodiscard]] int index_of(const std::string& name) const noexcept;

  // The row's width is fixed from here on (the rings are sized for it).
  void freeze() noexcept { frozen_ = true; }
  [[nodiscard]] bool frozen() const noexcept { return frozen_; }

  // The current values as contiguous pieces in names() order (every chunk but the last is
  // full). Non-RT: the executive takes them once, after freeze().
  [[nodiscard]] std::vector<std::span<const double>> pieces() const;

  // Current value of signal i (i < size()).
  [[nodiscard]] double value(std::size_t i) const noexcept {
    return chunks_[i / kChunkValues][i % kChunkValues];
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<double[]>> chunks_;
  bool frozen_ = false;
};

}  // namespace moth::rt
