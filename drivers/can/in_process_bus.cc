#include "drivers/can/in_process_bus.h"

#include <stdexcept>
#include <string>

namespace moth::drivers::can {

class InProcessBus::Endpoint final : public Transport {
 public:
  Endpoint(InProcessBus& bus, const EndpointConfig& config)
      : bus_(bus), config_(config), queue_(config.queue_capacity) {}

  IoResult send(std::span<const CanFrame> frames) noexcept override {
    IoResult result;
    for (const CanFrame& frame : frames) {
      if (!is_valid(frame) || (frame.fd && !config_.fd_frames)) {
        result.status = CanStatus::kInvalidFrame;
        break;
      }
      bus_.deliver(*this, frame);
      ++result.count;
    }
    counters_.frames_sent += result.count;
    counters_.send_dropped += frames.size() - result.count;
    return result;
  }

  IoResult receive(std::span<CanFrame> out) noexcept override {
    IoResult result;
    while (result.count < out.size() && size_ > 0) {
      const CanFrame& frame = queue_[head_];
      out[result.count++] = frame;
      decode_error_frame(frame, counters_);
      head_ = (head_ + 1) % queue_.size();
      --size_;
    }
    counters_.frames_received += result.count;
    return result;
  }

  [[nodiscard]] const TransportCounters& counters() const noexcept override { return counters_; }
  [[nodiscard]] int last_errno() const noexcept override { return 0; }

  [[nodiscard]] bool accepts(const CanFrame& frame) const noexcept {
    if (frame.fd && !config_.fd_frames) return false;
    if (frame.error) return (frame.id & config_.error_mask) != 0;
    for (const CanFilter& filter : config_.filters) {
      if (filter.matches(frame)) return true;
    }
    return false;
  }

  [[nodiscard]] bool receives_own() const noexcept { return config_.receive_own_messages; }

  void push(const CanFrame& frame, std::int64_t now_ns, std::int32_t interface_index) noexcept {
    if (size_ == queue_.size()) {
      ++counters_.receive_dropped;
      return;
    }
    CanFrame& slot = queue_[(head_ + size_) % queue_.size()];
    slot = frame;
    slot.receive_time_ns = now_ns;
    slot.interface_index = interface_index;
    ++size_;
  }

 private:
  InProcessBus& bus_;
  EndpointConfig config_;
  std::vector<CanFrame> queue_;  // ring buffer, sized at construction
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  TransportCounters counters_;
};

InProcessBus::InProcessBus(const std::vector<EndpointConfig>& endpoints,
                           std::int32_t interface_index)
    : interface_index_(interface_index) {
  endpoints_.reserve(endpoints.size());
  for (std::size_t i = 0; i < endpoints.size(); ++i) {
    if (endpoints[i].queue_capacity == 0) {
      throw std::invalid_argument("InProcessBus: endpoint " + std::to_string(i) +
                                  ": queue_capacity: expected at least 1, got 0");
    }
    endpoints_.push_back(std::make_unique<Endpoint>(*this, endpoints[i]));
  }
}

InProcessBus::~InProcessBus() = default;

Transport& InProcessBus::endpoint(std::size_t i) {
  if (i >= endpoints_.size()) {
    throw std::out_of_range("InProcessBus: endpoint " + std::to_string(i) + ": expected < " +
                            std::to_string(endpoints_.size()));
  }
  return *endpoints_[i];
}

void InProcessBus::deliver(const Endpoint& sender, const CanFrame& frame) noexcept {
  for (const auto& endpoint : endpoints_) {
    if (endpoint.get() == &sender && !sender.receives_own()) continue;
    if (endpoint->accepts(frame)) endpoint->push(frame, now_ns_, interface_index_);
  }
}

}  // namespace moth::drivers::can
