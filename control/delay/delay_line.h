#pragma once
// The communication delay between earth and orbit (thesis §2.2.1, Fig. 2.1): a sample pushed at
// cycle k comes out at cycle k + N, N = t_delay / period, exactly to the sample.
//
// A ring of N + 1 fixed-size samples, allocated once at configure time. Until the first pushed
// sample has travelled the whole delay, the line returns the initial sample it was filled with
// (what the far side assumes before anything has arrived: the operator at rest, the arms at their
// start pose). N = 0 passes each sample straight through, in the same cycle.
//
// Lifecycle: configure() (non-RT: validates, allocates, fills), push() each cycle (RT: copies one
// sample in and returns a reference to the one leaving; no allocation, no branches on the delay).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace moth::control {

// Longest delay a line accepts. 10 s (thesis §2.5: 5 s; the issue: "at least 10 s") fits many
// times; the limit only keeps a typo (5000 instead of 5) from allocating gigabytes.
inline constexpr double kMaxDelay_s = 120.0;

// Number of periods in delay_s. Throws std::invalid_argument, naming `what`, when delay_s is
// negative, not finite, longer than kMaxDelay_s, or not a whole number of periods (within 1e-6 of
// a period: the delay line is exact to the sample, so a delay it cannot represent is an error,
// not something to round silently); or when period_s is not positive.
[[nodiscard]] std::size_t delay_samples(double delay_s, double period_s,
                                        const char* what = "delay_s");

template <class Sample>
class DelayLine {
 public:
  // Sizes the ring for delay_s and fills it with `initial`. Non-RT; throws (see delay_samples).
  void configure(double delay_s, double period_s, const Sample& initial,
                 const char* what = "delay_s") {
    samples_ = control::delay_samples(delay_s, period_s, what);
    ring_.assign(samples_ + 1, initial);
    head_ = 0;
    pushed_ = 0;
  }

  // Refills the ring with `initial` (a restart). Allocation-free.
  void reset(const Sample& initial) noexcept {
    for (Sample& s : ring_) s = initial;
    head_ = 0;
    pushed_ = 0;
  }

  // Pushes this cycle's sample and returns the one sent delay_samples() cycles ago (this one when
  // the delay is 0). The reference stays valid until the next push. RT-safe after configure().
  const Sample& push(const Sample& sample) noexcept {
    ring_[head_] = sample;
    // With N + 1 slots, the slot after the one just written holds the sample pushed N cycles
    // ago (for N = 0 that is the same slot: the sample passes straight through).
    head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
    ++pushed_;
    return ring_[head_];
  }

  [[nodiscard]] std::size_t delay_samples() const noexcept { return samples_; }
  // True once the sample returned by push() is a real one, not the initial fill.
  [[nodiscard]] bool filled() const noexcept { return pushed_ > samples_; }
  [[nodiscard]] bool configured() const noexcept { return !ring_.empty(); }

 private:
  std::vector<Sample> ring_;  // N + 1 samples; sized at configure
  std::size_t samples_{};     // N
  std::size_t head_{};        // the slot the next push writes
  std::uint64_t pushed_{};
};

}  // namespace moth::control
