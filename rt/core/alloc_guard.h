#pragma once
// Allocation guard: counts heap allocations made on threads marked real-time.
//
// The counting hook (rt/alloc_hook/, an object library) replaces global operator new and, in
// builds without a sanitizer, malloc/calloc/realloc. Executables that link it (every test, the
// moth binary) count; a program without it reports hook_installed() == false and counts zero.
// This turns "the RT cycle does not allocate" into a test assertion.
#include <cstdint>

namespace moth::rt {

// True when the counting hook is linked into this program.
bool allocation_hook_installed();

// Marks the calling thread as an RT thread (or not). The executive marks its cycle thread
// after start(); tests may mark their own thread around a region.
void mark_this_thread_rt(bool is_rt);
bool this_thread_is_rt();

// Allocations made on threads while they were marked RT, since program start.
std::uint64_t rt_allocation_count();

// Allocations made by the calling thread, since it started (marked or not).
std::uint64_t this_thread_allocation_count();

// Counts the calling thread's allocations from construction on:
//   AllocationCounter counter;  solve(...);  EXPECT_EQ(counter.count(), 0u);
class AllocationCounter {
 public:
  AllocationCounter() : start_(this_thread_allocation_count()) {}
  [[nodiscard]] std::uint64_t count() const { return this_thread_allocation_count() - start_; }

 private:
  std::uint64_t start_;
};

// Marks the calling thread RT for the scope (restores the previous mark on exit).
class ScopedRtThread {
 public:
  ScopedRtThread() : previous_(this_thread_is_rt()) { mark_this_thread_rt(true); }
  ~ScopedRtThread() { mark_this_thread_rt(previous_); }
  ScopedRtThread(const ScopedRtThread&) = delete;
  ScopedRtThread& operator=(const ScopedRtThread&) = delete;

 private:
  bool previous_;
};

namespace detail {
// Called by the hook on every allocation. Must not allocate.
void note_allocation() noexcept;
}  // namespace detail

}  // namespace moth::rt
