#pragma once
// Inputs from outside the cycle: named slots, each a LatestValue (triple buffer) of one
// trivially copyable type, for what an outside source sets and a task reads (the operator's
// master force over DDS, a set-point, a parameter set).
//
// Lifecycle. At configure time the task that reads a slot registers it by name and keeps the
// InputReader; the executive then freezes the registry. After that, a non-RT source looks the
// slot up by name and gets an InputWriter (one writer at a time per slot: the triple buffer has
// a single writer; a writer handle released by its destructor can be taken again, e.g. by the
// next DDS session). Nothing is looked up by name on the cycle.
//
// Stamps. Each write carries a sequence number (1 for the first write, +1 for each one after;
// 0: never written) and the CLOCK_MONOTONIC time of the write, so the reader knows whether
// anything ever arrived and how old it is. Reads and writes are wait-free and never allocate.
#include <atomic>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <utility>
#include <vector>

#include "rt/core/cycle_clock.h"
#include "rt/core/latest_value.h"

namespace moth::rt {

struct InputStamp {
  std::uint64_t sequence{};   // 0: nothing was ever written
  std::int64_t written_ns{};  // CLOCK_MONOTONIC time of the write
};

namespace detail {

template <class T>
struct StampedInput {
  T value{};
  InputStamp stamp{};
};

class InputSlotBase {
 public:
  InputSlotBase(std::string name, std::type_index type) : name_(std::move(name)), type_(type) {}
  virtual ~InputSlotBase() = default;
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] std::type_index type() const noexcept { return type_; }
  std::atomic<bool> writer_taken{false};

 private:
  std::string name_;
  std::type_index type_;
};

template <class T>
class InputSlot final : public InputSlotBase {
 public:
  explicit InputSlot(std::string name) : InputSlotBase(std::move(name), typeid(T)) {}
  LatestValue<StampedInput<T>> buffer;
  std::uint64_t last_sequence = 0;  // writer side; handed from writer to writer by writer_taken
};

}  // namespace detail

// The reading side of a slot, kept by the task that registered it. RT-safe.
template <class T>
class InputReader {
 public:
  InputReader() = default;  // unbound until the task registers its slot
  InputReader(InputReader&& other) noexcept
      : slot_(std::exchange(other.slot_, nullptr)), latest_(other.latest_) {}
  InputReader& operator=(InputReader&& other) noexcept {
    slot_ = std::exchange(other.slot_, nullptr);
    latest_ = other.latest_;
    return *this;
  }
  InputReader(const InputReader&) = delete;
  InputReader& operator=(const InputReader&) = delete;

  // Takes the newest value if one arrived since the last call: true when it did. Wait-free.
  bool update() noexcept {
    detail::StampedInput<T> fresh;
    if (slot_ == nullptr || !slot_->buffer.read_if_new(fresh)) return false;
    latest_ = fresh;
    return true;
  }
  [[nodiscard]] bool has_value() const noexcept { return latest_.stamp.sequence != 0; }
  // The value taken by the last update() that returned true; T{} until then.
  [[nodiscard]] const T& value() const noexcept { return latest_.value; }
  [[nodiscard]] const InputStamp& stamp() const noexcept { return latest_.stamp; }
  // Age of the value at CLOCK_MONOTONIC time now_ns (meaningful only when has_value()).
  [[nodiscard]] std::int64_t age_ns(std::int64_t now_ns) const noexcept {
    return now_ns - latest_.stamp.written_ns;
  }
  [[nodiscard]] bool bound() const noexcept { return slot_ != nullptr; }

 private:
  friend class InputRegistry;
  explicit InputReader(detail::InputSlot<T>* slot) noexcept : slot_(slot) {}
  detail::InputSlot<T>* slot_ = nullptr;
  detail::StampedInput<T> latest_{};
};

// The writing side of a slot (non-RT source; wait-free, so it may also sit on a driver thread).
template <class T>
class InputWriter {
 public:
  InputWriter(InputWriter&& other) noexcept : slot_(other.slot_) { other.slot_ = nullptr; }
  InputWriter& operator=(InputWriter&&) = delete;
  InputWriter(const InputWriter&) = delete;
  InputWriter& operator=(const InputWriter&) = delete;
  ~InputWriter() {
    // Release: the next writer's acquire sees this one's buffer state and sequence.
    if (slot_ != nullptr) slot_->writer_taken.store(false, std::memory_order_release);
  }

  // Publishes `value`, stamped with the next sequence number and the time now (or written_ns).
  void write(const T& value) noexcept { write(value, monotonic_now_ns()); }
  void write(const T& value, std::int64_t written_ns) noexcept {
    detail::StampedInput<T> sample{value, {++slot_->last_sequence, written_ns}};
    slot_->buffer.write(sample);
  }
  // Sequence number of the last write of any writer of this slot (0: none yet).
  [[nodiscard]] std::uint64_t last_sequence() const noexcept { return slot_->last_sequence; }
  [[nodiscard]] const std::string& name() const noexcept { return slot_->name(); }

 private:
  friend class InputRegistry;
  explicit InputWriter(detail::InputSlot<T>* slot) noexcept : slot_(slot) {}
  detail::InputSlot<T>* slot_;
};

class InputRegistry {
 public:
  // Configure time, by the task that reads the slot. Throws std::invalid_argument on an empty or
  // duplicate name, std::logic_error once frozen.
  template <class T>
  InputReader<T> add(const std::string& name) {
    static_assert(std::is_trivially_copyable_v<T>, "input slots hold trivially copyable values");
    check_new(name);
    auto slot = std::make_unique<detail::InputSlot<T>>(name);
    auto* raw = slot.get();
    slots_.push_back(std::move(slot));
    return InputReader<T>(raw);
  }

  // After configure (frozen), any non-RT thread. Throws std::invalid_argument when no slot has
  // this name or it holds another type, std::logic_error before the freeze or while another
  // writer holds the slot.
  template <class T>
  InputWriter<T> writer(const std::string& name) {
    detail::InputSlotBase& base = find_for_writer(name, typeid(T));
    bool expected = false;
    if (!base.writer_taken.compare_exchange_strong(expected, true, std::memory_order_acquire)) {
      throw std::logic_error("input '" + name + "' already has a writer");
    }
    return InputWriter<T>(static_cast<detail::InputSlot<T>*>(&base));
  }

  void freeze() noexcept { frozen_.store(true, std::memory_order_release); }
  [[nodiscard]] bool frozen() const noexcept { return frozen_.load(std::memory_order_acquire); }
  [[nodiscard]] bool contains(const std::string& name) const noexcept;
  [[nodiscard]] std::vector<std::string> names() const;

 private:
  void check_new(const std::string& name) const;
  detail::InputSlotBase& find_for_writer(const std::string& name, std::type_index type) const;

  std::vector<std::unique_ptr<detail::InputSlotBase>> slots_;  // fixed once frozen
  std::atomic<bool> frozen_{false};
};

}  // namespace moth::rt
