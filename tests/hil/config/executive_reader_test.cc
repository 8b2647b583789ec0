// The executive reader: one default per value (rt::ExecutiveConfig's), one error per mistake.
#include "hil/config/executive_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace moth::hil::config {
namespace {

using ::testing::ElementsAre;

TEST(ExecutiveReader, AnEmptyMappingKeepsTheStructDefaults) {
  Document doc = Document::parse("executive: {}\n", "e.yaml");
  Map root = doc.root();
  Map e = root.map("executive");
  rt::ExecutiveConfig read;
  read_executive(e, read);
  e.done();
  root.done();
  const rt::ExecutiveConfig defaults;
  EXPECT_FALSE(doc.has_errors());
  EXPECT_EQ(read.period_ns, defaults.period_ns);
  EXPECT_EQ(read.clock, defaults.clock);
  EXPECT_EQ(read.overrun_policy, defaults.overrun_policy);
  EXPECT_EQ(read.log_every_n_cycles, defaults.log_every_n_cycles);
  EXPECT_EQ(read.safe_stop_timeout_s, defaults.safe_stop_timeout_s);
  EXPECT_EQ(read.rt.priority, defaults.rt.priority);
  EXPECT_EQ(read.rt.stack_prefault_bytes, defaults.rt.stack_prefault_bytes);
  EXPECT_EQ(read.rt.heap_reserve_bytes, defaults.rt.heap_reserve_bytes);
}

TEST(ExecutiveReader, ReadsEveryKey) {
  Document doc = Document::parse(
      "period_s: 0.0005\nclock: realtime\noverrun_policy: late\nlog_every_n_cycles: 10\n"
      "safe_stop_timeout_s: 3\nrt: {lock_memory: false, priority: 90, cpu: 2, hardware_cpu: 3, "
      "stack_prefault_kB: "
      "256, "
      "heap_reserve_MB: 8}\n",
      "e.yaml");
  Map root = doc.root();
  rt::ExecutiveConfig c;
  read_executive(root, c);
  root.done();
  EXPECT_FALSE(doc.has_errors());
  EXPECT_EQ(c.period_ns, 500'000);
  EXPECT_EQ(c.clock, rt::ClockKind::kRealtime);
  EXPECT_EQ(c.overrun_policy, rt::OverrunPolicy::kLate);
  EXPECT_EQ(c.log_every_n_cycles, 10);
  EXPECT_EQ(c.safe_stop_timeout_s, 3.0);
  EXPECT_FALSE(c.rt.lock_memory);
  EXPECT_EQ(c.rt.priority, 90);
  EXPECT_EQ(c.rt.cpu, 2);
  EXPECT_EQ(c.rt.hardware_cpu, 3);
  EXPECT_EQ(c.rt.stack_prefault_bytes, 256 * 1024);
  EXPECT_EQ(c.rt.heap_reserve_bytes, 8 * 1024 * 1024);
}

TEST(ExecutiveReader, AZeroPeriodIsOneErrorAndKeepsTheDefault) {
  Document doc = Document::parse("period_s: 0\n", "e.yaml");
  Map root = doc.root();
  rt::ExecutiveConfig c;
  read_executive(root, c);
  root.done();
  EXPECT_THAT(doc.errors(),
              ElementsAre("e.yaml:1:11: period_s: expected a number in [1e-05, 1], got 0"));
  EXPECT_EQ(c.period_ns, rt::ExecutiveConfig{}.period_ns);  // nothing downstream divides by 0
}

TEST(ExecutiveReader, TheHardwareThreadOnTheCycleThreadsCpuIsRefused) {
  Document doc = Document::parse("rt: {cpu: 1, hardware_cpu: 1}\n", "e.yaml");
  Map root = doc.root();
  rt::ExecutiveConfig c;
  read_executive(root, c);
  root.done();
  ASSERT_EQ(doc.errors().size(), 1U);
  EXPECT_THAT(doc.errors()[0], ::testing::HasSubstr("hardware_cpu: expected a CPU other than "
                                                    "rt.cpu (1)"));
  EXPECT_EQ(c.rt.hardware_cpu, -1);
  // Unpinned cycle thread, or another CPU: fine.
  for (const char* text : {"rt: {hardware_cpu: 1}\n", "rt: {cpu: 0, hardware_cpu: 1}\n"}) {
    Document ok = Document::parse(text, "e.yaml");
    Map r = ok.root();
    rt::ExecutiveConfig k;
    read_executive(r, k);
    r.done();
    EXPECT_FALSE(ok.has_errors()) << text;
    EXPECT_EQ(k.rt.hardware_cpu, 1);
  }
}

}  // namespace
}  // namespace moth::hil::config
