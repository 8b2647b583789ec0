#include "rt/core/executive.h"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#include "rt/core/alloc_guard.h"
#include "rt/core/cycle_clock.h"

namespace moth::rt {

Executive::Executive(const ExecutiveConfig& config, std::vector<Task*> tasks)
    : config_(config), tasks_(std::move(tasks)), stats_(std::make_unique<CycleStats>()) {
  stats_->task_count = tasks_.size();
  stats_->task_time = std::make_unique<LogHistogram[]>(tasks_.size());
  for (Task* task : tasks_) hardware_stand_in_.push_back(task->stands_in_for_hardware());
  is_concurrent_.assign(tasks_.size(), false);
  if (config_.concurrent_hardware) {
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      if (hardware_stand_in_[i] && tasks_[i]->steps_concurrently()) {
        concurrent_.push_back(i);
        is_concurrent_[i] = true;
      }
    }
  }
  hardware_status_.assign(concurrent_.size(), Status::kOk);
  hardware_step_ns_.assign(concurrent_.size(), 0);
  if (config_.period_ns <= 0) throw std::invalid_argument("executive: period must be positive");
  if (config_.log_every_n_cycles < 1) config_.log_every_n_cycles = 1;
  if (!(config_.row_buffer_s > 0.0)) {
    throw std::invalid_argument("executive: row_buffer_s must be positive");
  }
}

Executive::~Executive() = default;

void Executive::configure() {
  if (configured_) throw std::logic_error("executive: configured twice");
  TaskSetup setup{signals_, static_cast<double>(config_.period_ns) * 1e-9, config_.clock, &inputs_,
                  !concurrent_.empty()};
  for (Task* task : tasks_) {
    try {
      task->configure(setup);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("task '") + task->name() + "': " + e.what());
    }
  }
  // Every task has registered what it writes and reads: the row width and the input slots are
  // fixed from here on, and each consumer's ring holds row_buffer_s of logged rows.
  signals_.freeze();
  inputs_.freeze();
  const double rows_per_s =
      1e9 / (static_cast<double>(config_.period_ns) * config_.log_every_n_cycles);
  rows_.configure(signals_, static_cast<std::size_t>(std::ceil(config_.row_buffer_s * rows_per_s)));
  configured_ = true;
}

RowConsumer& Executive::add_row_consumer(const std::string& name) {
  if (!configured_ || ran_) {
    throw std::logic_error("row consumer '" + name +
                           "': register it after configure() and before run()");
  }
  return rows_.add(name);
}

void Executive::add_row_sink(const std::string& name, RowSink& sink) {
  RowConsumer& consumer = add_row_consumer(name);
  sinks_.emplace_back(&consumer, &sink);
}

std::size_t Executive::drain_sinks() {
  std::size_t drained = 0;
  for (auto& [consumer, sink] : sinks_) {
    drained += consumer->drain([sink](const RowView& row) { sink->on_row(row); });
  }
  return drained;
}

void Executive::apply(Event event) noexcept {
  const State now = state_.load(std::memory_order_relaxed);
  const auto next = next_state(now, event, fault_latched_);
  if (next) state_.store(*next, std::memory_order_release);
}

void Executive::latch_fault(const CycleTime& time, const char* who, const char* reason) noexcept {
  if (fault_latched_) return;  // keep the first cause
  fault_latched_ = true;
  fault_.set("fault at cycle %llu (t=%.3f s): %s: %s", static_cast<unsigned long long>(time.cycle),
             time.time_s, who, reason);
}

namespace {

inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// The hand-over waits on the kernel futex directly, not std::atomic::wait: it needs a timeout,
// and the waker must wake exactly this waiter (libstdc++ keeps its waiter count in a pool shared
// by the process and may skip the wake-up for a waiter it does not know of). No user-space lock.
// Returns when *word != expected, on a wake-up, a signal or the timeout (the caller re-checks).
void futex_wait(std::atomic<std::uint32_t>& word, std::uint32_t expected,
                std::int64_t timeout_ns) noexcept {
  static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));
  timespec timeout{static_cast<time_t>(timeout_ns / 1'000'000'000),
                   static_cast<long>(timeout_ns % 1'000'000'000)};
  (void)syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT_PRIVATE, expected,
                timeout_ns >= 0 ? &timeout : nullptr, nullptr, 0);
}

void futex_wake(std::atomic<std::uint32_t>& word) noexcept {
  (void)syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE_PRIVATE, 1, nullptr,
                nullptr, 0);
}

// A concurrent step that has not finished after this long is a fault (the plant hung).
constexpr std::int64_t kHardwareStepTimeoutNs = 2'000'000'000;
// The cycle thread spins this long for the hardware thread before it sleeps on the futex.
constexpr std::int64_t kHardwareSpinNs = 50'000;

}  // namespace

void Executive::hardware_thread_main() {
  if (config_.clock == ClockKind::kRealtime) {
    // Its own CPU (rt.hardware_cpu, not the cycle thread's), SCHED_FIFO at the same priority;
    // the process-wide steps are the cycle thread's.
    RtSetupConfig rt = config_.rt;
    rt.cpu = config_.rt.hardware_cpu;
    rt.lock_memory = false;
    rt.heap_reserve_bytes = 0;
    hardware_report_ = prepare_this_thread(rt);
    for (RtStepResult& step : hardware_report_.steps) {
      step.step = "hardware-thread " + step.step;
      const auto key = step.detail.find("rt.cpu");
      if (key != std::string::npos) step.detail.replace(key, 6, "rt.hardware_cpu");
    }
  }
  try {
    for (std::size_t i : concurrent_) tasks_[i]->prepare_thread();
  } catch (const std::exception& e) {
    // run() reports it before the first cycle; an exception must not leave this thread.
    hardware_error_ = e.what();
    hardware_ready_.store(true, std::memory_order_release);
    return;
  }
  mark_this_thread_rt(true);
  hardware_ready_.store(true, std::memory_order_release);
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t kick = kick_.load(std::memory_order_acquire);
    while (kick == seen) {
      futex_wait(kick_, seen, -1);
      kick = kick_.load(std::memory_order_acquire);
    }
    if (hardware_quit_.load(std::memory_order_acquire)) break;
    seen = kick;
    for (std::size_t k = 0; k < concurrent_.size(); ++k) {
      const std::int64_t t0 = monotonic_now_ns();
      hardware_status_[k] = tasks_[concurrent_[k]]->step(hardware_time_);
      hardware_step_ns_[k] = monotonic_now_ns() - t0;
    }
    done_.store(kick, std::memory_order_release);
    futex_wake(done_);
  }
  mark_this_thread_rt(false);
}

void Executive::kick_hardware(const CycleTime& time) noexcept {
  hardware_time_ = time;
  kick_.fetch_add(1, std::memory_order_release);
  futex_wake(kick_);
}

bool Executive::wait_for_hardware() noexcept {
  // The hardware thread usually finishes while the other tasks step; spin briefly, then sleep
  // on the counter (a loaded machine may have descheduled it), up to the timeout.
  const std::uint32_t target = kick_.load(std::memory_order_relaxed);
  const std::int64_t start_ns = monotonic_now_ns();
  for (std::uint32_t v = done_.load(std::memory_order_acquire); v != target;
       v = done_.load(std::memory_order_acquire)) {
    const std::int64_t waited_ns = monotonic_now_ns() - start_ns;
    if (waited_ns >= kHardwareStepTimeoutNs) return false;
    if (waited_ns < kHardwareSpinNs) {
      cpu_relax();
    } else {
      futex_wait(done_, v, kHardwareStepTimeoutNs - waited_ns);
    }
  }
  return true;
}

void Executive::cycle_thread_main() {
  if (config_.clock == ClockKind::kRealtime) thread_report_ = prepare_this_thread(config_.rt);
  thread_report_.append(hardware_report_);
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (!is_concurrent_[i]) tasks_[i]->prepare_thread();
  }
  const std::uint64_t allocations_before = rt_allocation_count();
  mark_this_thread_rt(true);
  apply(Event::kArm);
  thread_ready_.store(true, std::memory_order_release);

  // Armed: wait for the start (or a stop before anything moved).
  Request request{};
  for (;;) {
    if (requests_.try_pop(request)) {
      if (request == Request::kStart) break;
      apply(Event::kStop);
      mark_this_thread_rt(false);
      thread_done_.store(true, std::memory_order_release);  // no row will come
      return;
    }
    sleep_until_ns(monotonic_now_ns() + 100'000);
  }
  apply(Event::kStart);

  CycleClock clock(config_.clock);
  const std::int64_t period_ns = config_.period_ns;
  const double period_s = static_cast<double>(period_ns) * 1e-9;
  const std::int64_t origin_ns = clock.origin_ns(period_ns);
  const auto run_cycles = static_cast<std::uint64_t>(std::llround(config_.duration_s / period_s));
  const auto stop_timeout_cycles =
      static_cast<std::uint64_t>(std::llround(config_.safe_stop_timeout_s / period_s));
  std::int64_t deadline_ns = origin_ns;
  std::uint64_t slot = 0;          // deadline index, skipped slots included
  std::uint64_t stopping_since = 0;  // slot of the first stopping cycle
  bool stopping_started = false;
  bool started = false;

  while (!is_terminal(state_.load(std::memory_order_relaxed))) {
    const std::int64_t wake_ns = clock.wait_until(deadline_ns);
    const std::int64_t work_start_ns = monotonic_now_ns();
    if (config_.clock == ClockKind::kRealtime) stats_->wakeup_latency.record(wake_ns - deadline_ns);

    while (requests_.try_pop(request)) {
      if (request == Request::kStop) {
        apply(Event::kStop);
      } else {
        ignored_requests_.fetch_add(1, std::memory_order_relaxed);
      }
    }

    const CycleTime time{slot, static_cast<double>(deadline_ns - origin_ns) * 1e-9, period_s};
    State state = state_.load(std::memory_order_relaxed);
    if (state == State::kRunning) {
      if (!started) {
        started = true;
        for (Task* task : tasks_) {
          if (task->start(time) != Status::kOk) {
            latch_fault(time, task->name(), task->fault_reason());
            break;
          }
        }
      }
      if (!fault_latched_) {
        // Concurrent hardware: take in what the others wrote last cycle, then step beside them.
        const bool concurrent = !concurrent_.empty();
        if (concurrent) {
          for (std::size_t i : concurrent_) tasks_[i]->before_step(time);
          kick_hardware(time);
        }
        std::int64_t before_ns = monotonic_now_ns();
        std::int64_t control_ns = 0;
        for (std::size_t i = 0; i < tasks_.size(); ++i) {
          if (is_concurrent_[i]) continue;
          tasks_[i]->before_step(time);
          const Status status = tasks_[i]->step(time);
          if (status == Status::kOk) tasks_[i]->after_step(time);
          const std::int64_t after_ns = monotonic_now_ns();
          stats_->task_time[i].record(after_ns - before_ns);
          if (!hardware_stand_in_[i]) control_ns += after_ns - before_ns;
          before_ns = after_ns;
          if (status != Status::kOk) {
            latch_fault(time, tasks_[i]->name(), tasks_[i]->fault_reason());
            break;
          }
        }
        if (concurrent && !wait_for_hardware()) {
          // The plant still steps: nothing may touch it (no after_step, no safe-stop steps).
          hardware_hung_ = true;
          latch_fault(time, tasks_[concurrent_.front()]->name(),
                      "hardware thread: step not done within 2 s");
        } else if (concurrent) {
          for (std::size_t k = 0; k < concurrent_.size(); ++k) {
            const std::size_t i = concurrent_[k];
            stats_->task_time[i].record(hardware_step_ns_[k]);
            if (hardware_status_[k] == Status::kOk) {
              tasks_[i]->after_step(time);
            } else {
              latch_fault(time, tasks_[i]->name(), tasks_[i]->fault_reason());
            }
          }
        }
        stats_->control_time.record(control_ns);
      }
      if (fault_latched_) {
        apply(Event::kFault);
      } else if (slot + 1 >= run_cycles) {
        apply(Event::kDurationElapsed);
      }
    } else if (state == State::kStopping) {
      // The timeout counts from the safe stop's first cycle, however it began (duration, fault,
      // or a stop request, which lands here in the cycle that received it).
      if (!stopping_started) {
        stopping_started = true;
        stopping_since = slot;
      }
      bool all_done = true;
      for (std::size_t i = 0; i < tasks_.size(); ++i) {
        if (hardware_hung_ && is_concurrent_[i]) continue;
        if (tasks_[i]->stopping_step(time) != StopProgress::kDone) all_done = false;
      }
      if (all_done || slot - stopping_since >= stop_timeout_cycles) {
        for (std::size_t i = 0; i < tasks_.size(); ++i) {
          if (!(hardware_hung_ && is_concurrent_[i])) tasks_[i]->stop(time);
        }
        if (!all_done) {
          if (fault_.empty()) {
            fault_.set("fault at cycle %llu (t=%.3f s): executive: safe stop did not finish within %.3f s",
                       static_cast<unsigned long long>(time.cycle), time.time_s,
                       config_.safe_stop_timeout_s);
          }
          apply(Event::kFault);
        } else {
          apply(Event::kStopComplete);
        }
      }
    }

    if (slot % static_cast<std::uint64_t>(config_.log_every_n_cycles) == 0) {
      // Stepped: virtual time, so wait for every consumer rather than lose a row. Real time: a
      // full ring drops the row for that consumer only, and counts it.
      rows_.push(slot, time.time_s, config_.clock == ClockKind::kStepped);
    }
    cycles_run_.fetch_add(1, std::memory_order_relaxed);
    sim_time_ns_.store(deadline_ns - origin_ns, std::memory_order_relaxed);
    stats_->cycles.fetch_add(1, std::memory_order_relaxed);

    const std::int64_t end_ns = monotonic_now_ns();
    stats_->compute_time.record(end_ns - work_start_ns);
    if (config_.clock == ClockKind::kStepped) {
      deadline_ns += period_ns;
      ++slot;
    } else {
      const NextSlot next = next_slot(deadline_ns, end_ns, period_ns, config_.overrun_policy);
      if (next.overrun) stats_->overruns.fetch_add(1, std::memory_order_relaxed);
      stats_->missed_slots.fetch_add(next.missed, std::memory_order_relaxed);
      deadline_ns = next.deadline_ns;
      slot += 1 + next.missed;
    }
  }
  rt_allocations_.store(rt_allocation_count() - allocations_before, std::memory_order_relaxed);
  mark_this_thread_rt(false);
  thread_done_.store(true, std::memory_order_release);
}

RunResult Executive::run(RunObserver& observer) {
  if (!configured_) configure();
  if (ran_) throw std::logic_error("executive: run() called twice");
  ran_ = true;
  RunResult result;
  result.allocation_guard_active = allocation_hook_installed();
  if (config_.clock == ClockKind::kRealtime) result.rt_setup = prepare_process(config_.rt);

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  // The hardware thread is started here, on the caller's thread, before the cycle thread: it
  // inherits neither the cycle thread's CPU nor its priority, and a failure to start it is an
  // error of run() before any cycle, not a termination inside the cycle thread.
  std::thread hardware;
  if (!concurrent_.empty()) {
    try {
      hardware = std::thread([this] { hardware_thread_main(); });
    } catch (const std::system_error& e) {
      throw std::runtime_error(std::string("executive: cannot start the hardware thread: ") +
                               e.what());
    }
    while (!hardware_ready_.load(std::memory_order_acquire)) std::this_thread::yield();
    if (!hardware_error_.empty()) {
      hardware.join();
      throw std::runtime_error("executive: the hardware thread's set-up failed: " +
                               hardware_error_);
    }
  }
  struct JoinHardware {
    Executive& e;
    std::thread& t;
    ~JoinHardware() {
      if (!t.joinable()) return;
      // Joined after the cycle thread; a hung step (a timeout fault) is waited for here: the
      // thread still owns the task.
      e.hardware_quit_.store(true, std::memory_order_release);
      e.kick_.fetch_add(1, std::memory_order_release);
      futex_wake(e.kick_);
      t.join();
    }
  } join_hardware{*this, hardware};
  std::thread cycle_thread([this] { cycle_thread_main(); });
  // An exception on this thread from here on (a row sink's, the observer's) must not destroy the
  // running cycle thread: that is std::terminate, the rig left without its safe stop. Unwinding,
  // the cycle thread is asked for the safe stop and joined; then the exception goes on. Stepped,
  // the cycle thread waits for room in every ring, so this thread's rings are kept empty
  // meanwhile: their rows are dropped (the sink that threw is not called again).
  struct StopCycleThread {
    Executive& e;
    std::thread& t;
    ~StopCycleThread() {
      if (!t.joinable()) return;
      bool stop_sent = false;
      while (!e.thread_done_.load(std::memory_order_acquire)) {
        if (!stop_sent) stop_sent = e.requests_.try_push(Request::kStop);
        std::size_t dropped = 0;
        for (auto& entry : e.sinks_) dropped += entry.first->drain([](const RowView&) {});
        if (dropped == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      t.join();
      e.rows_.close();
    }
  } stop_cycle_thread{*this, cycle_thread};
  while (!thread_ready_.load(std::memory_order_acquire)) std::this_thread::yield();
  result.rt_setup.append(thread_report_);

  if (config_.rt.require && config_.clock == ClockKind::kRealtime && !result.rt_setup.all_ok()) {
    (void)requests_.try_push(Request::kStop);
    cycle_thread.join();
    rows_.close();
    std::string failed;
    for (const auto& s : result.rt_setup.steps) {
      if (!s.ok && !s.skipped) failed += "\n  " + s.step + ": " + s.detail;
    }
    throw std::runtime_error("RT set-up failed and --require-rt is set:" + failed);
  }
  (void)requests_.try_push(Request::kStart);

  bool stop_sent = false;
  double next_progress_s = 0.0;
  auto progress = [&] {
    return Progress{static_cast<double>(sim_time_ns_.load(std::memory_order_relaxed)) * 1e-9, wall_s(),
                    config_.duration_s, cycles_run_.load(std::memory_order_relaxed), state()};
  };
  for (;;) {
    // Read before draining: once the cycle thread is done, no row comes after this drain.
    const bool finished = thread_done_.load(std::memory_order_acquire);
    const std::size_t drained = drain_sinks();
    if (finished) break;
    if (!stop_sent && observer.stop_requested()) stop_sent = requests_.try_push(Request::kStop);
    if (wall_s() >= next_progress_s) {
      observer.on_progress(progress());
      next_progress_s = wall_s() + 0.2;
    }
    if (drained == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  cycle_thread.join();
  rows_.close();  // consumers on other threads see closed() and finish their last drain
  observer.on_progress(progress());

  result.state = state();
  if (result.state == State::kFault) result.fault = fault_.text;
  result.cycles = cycles_run_.load();
  result.sim_time_s = static_cast<double>(sim_time_ns_.load()) * 1e-9;
  result.wall_time_s = wall_s();
  result.rows_logged = rows_.rows_offered();
  for (const auto& consumer : rows_.consumers()) {
    result.rows_lost_per_consumer.push_back({consumer->name(), consumer->rows_lost()});
    result.rows_lost += consumer->rows_lost();
  }
  result.rt_allocations = rt_allocations_.load();
  result.ignored_requests = ignored_requests_.load();
  return result;
}

}  // namespace moth::rt
