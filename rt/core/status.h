#pragma once
// Results on the cycle path: an enum, never an exception or a string.
#include <cstdarg>
#include <cstdint>
#include <cstdio>

namespace moth::rt {

enum class [[nodiscard]] Status : std::uint8_t {
  kOk = 0,
  kFault,  // the task cannot go on; its fault_reason() says why; the executive safe-stops
};

// A fault description in fixed storage, so that reporting a fault on the RT path never
// allocates (the error path runs exactly when timing is worst).
struct FaultText {
  char text[192]{};

  // printf-style; truncates silently: a cut message beats an allocation on the fault path.
  __attribute__((format(printf, 2, 3))) void set(const char* format, ...) noexcept {
    va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof(text), format, args);
    va_end(args);
  }
  void clear() noexcept { text[0] = '\0'; }
  [[nodiscard]] bool empty() const noexcept { return text[0] == '\0'; }
};

}  // namespace moth::rt
