// Compiled into every test binary by moth_add_test (tests/CMakeLists.txt): a global environment
// that fails the binary when the allocation hook is missing or does not count, so that no test
// asserting "0 allocations" can pass because nothing was counted.
#include <gtest/gtest.h>

#include "rt/core/alloc_guard.h"

namespace moth::rt {
namespace {

class AllocationHookCheck final : public ::testing::Environment {
 public:
  // Non-fatal failures on purpose: a fatal one here makes gtest skip every test, and ctest
  // (gtest_discover_tests' SKIP_REGULAR_EXPRESSION) would report "skipped", not "failed". This
  // way the tests run and the binary exits non-zero.
  void SetUp() override {
    if (!allocation_hook_installed()) {
      ADD_FAILURE() << "the counting allocation hook (rt/core/alloc_hook) is not linked into "
                       "this test binary: its allocation counts would be 0 whatever happens";
      return;
    }
    // It must also count: one operator new on this thread is one allocation.
    AllocationCounter counter;
    auto* p = new int(7);
    asm volatile("" : : "g"(p) : "memory");  // keeps the allocation from being elided
    delete p;
    EXPECT_EQ(counter.count(), 1u) << "the allocation hook is linked but does not count";
  }
};

// Registered before main() (gtest_main) runs the tests; gtest owns the environment.
[[maybe_unused]] ::testing::Environment* const kCheck =
    ::testing::AddGlobalTestEnvironment(new AllocationHookCheck);

}  // namespace
}  // namespace moth::rt
