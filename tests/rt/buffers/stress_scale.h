#pragma once
// Iteration counts for the two-thread stress tests. The default keeps each test well under a
// second in RelWithDebInfo; ThreadSanitizer slows atomics and plain accesses by 5-15x, so the
// counts drop 4x there (still hundreds of thousands of hand-overs, enough for TSan to see every
// pairing of accesses). MOTH_STRESS_SCALE=<factor> multiplies them, e.g. 20 for a soak run.
#include <cstdint>
#include <cstdlib>

namespace moth::rt::test {

#if defined(__SANITIZE_THREAD__)
inline constexpr bool kUnderTsan = true;
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
inline constexpr bool kUnderTsan = true;
#else
inline constexpr bool kUnderTsan = false;
#endif
#else
inline constexpr bool kUnderTsan = false;
#endif

inline std::uint64_t stress_count(std::uint64_t base) {
  double scale = kUnderTsan ? 1.0 / 4.0 : 1.0;
  if (const char* env = std::getenv("MOTH_STRESS_SCALE")) {
    const double factor = std::strtod(env, nullptr);
    if (factor > 0.0) scale *= factor;
  }
  const auto n = static_cast<std::uint64_t>(static_cast<double>(base) * scale);
  return n < 1000 ? 1000 : n;
}

}  // namespace moth::rt::test
