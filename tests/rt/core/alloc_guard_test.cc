#include "rt/core/alloc_guard.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

namespace moth::rt {
namespace {

// Keeps the compiler from eliding a new/delete pair (allowed since C++14).
template <class T>
void escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
}

TEST(AllocationGuard, HookIsLinkedIntoTests) { EXPECT_TRUE(allocation_hook_installed()); }

TEST(AllocationGuard, CountsOperatorNewOnThisThread) {
  AllocationCounter counter;
  auto p = std::make_unique<int>(3);
  std::vector<double> v(100);
  escape(p.get());
  escape(v.data());
  EXPECT_EQ(counter.count(), 2u);
}

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
TEST(AllocationGuard, CountsMallocOnThisThread) {
  AllocationCounter counter;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_EQ(counter.count(), 1u);
}
#endif

TEST(AllocationGuard, CountsOnlyThreadsMarkedRt) {
  const std::uint64_t before = rt_allocation_count();
  std::thread unmarked([] {
    auto p = std::make_unique<int>(1);
    escape(p.get());
  });
  unmarked.join();
  EXPECT_EQ(rt_allocation_count(), before);
  std::thread marked([] {
    ScopedRtThread rt;
    auto p = std::make_unique<int>(1);
    auto q = std::make_unique<int>(2);
    escape(p.get());
    escape(q.get());
  });
  marked.join();
  EXPECT_EQ(rt_allocation_count(), before + 2);
}

TEST(AllocationGuard, NoAllocationCountsZero) {
  AllocationCounter counter;
  double sum = 0;
  for (int i = 0; i < 1000; ++i) sum += i;
  EXPECT_EQ(sum, 499500.0);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace moth::rt
