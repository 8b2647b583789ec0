#include "rt/core/alloc_guard.h"

#include <atomic>

// Defined (strongly) by rt/alloc_hook/alloc_hook.cc when that object is linked.
extern "C" __attribute__((weak)) const int moth_alloc_hook_present;

namespace moth::rt {
namespace {
// initial-exec: the counters are read inside malloc, where a lazily allocated TLS block would
// recurse.
__attribute__((tls_model("initial-exec"))) thread_local bool tl_is_rt = false;
__attribute__((tls_model("initial-exec"))) thread_local std::uint64_t tl_allocations = 0;
std::atomic<std::uint64_t> g_rt_allocations{0};
}  // namespace

bool allocation_hook_installed() { return &moth_alloc_hook_present != nullptr; }

void mark_this_thread_rt(bool is_rt) { tl_is_rt = is_rt; }
bool this_thread_is_rt() { return tl_is_rt; }

std::uint64_t rt_allocation_count() { return g_rt_allocations.load(std::memory_order_relaxed); }
std::uint64_t this_thread_allocation_count() { return tl_allocations; }

namespace detail {
void note_allocation() noexcept {
  ++tl_allocations;
  if (tl_is_rt) g_rt_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace detail

}  // namespace moth::rt
