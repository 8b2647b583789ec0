#include "drivers/axis/csp_axis.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "drivers/canopen/cob_id.h"
#include "drivers/canopen/pdo_config.h"

namespace moth::drivers {

namespace cia402 = canopen::cia402;

namespace {

std::string where(const CspAxisModel& model) { return "axis " + model.name; }

void require(bool ok, const CspAxisModel& model, const char* field, const std::string& expected,
             double got) {
  if (!ok) {
    throw std::invalid_argument(where(model) + ": " + field + ": expected " + expected + ", got " +
                                std::to_string(got));
  }
}

// The interpolation period as value * 10^index s with value <= 255 (0x60C2 sub 1 and 2).
std::pair<std::uint8_t, std::int8_t> interpolation_period(const CspAxisModel& model) {
  std::uint32_t value = model.cycle_period_us;
  // Try ms first (index -3), then 100 us, 10 us, 1 us.
  for (std::int8_t index = -3; index >= -6; --index) {
    const std::uint32_t scale = index == -3 ? 1000 : index == -4 ? 100 : index == -5 ? 10 : 1;
    if (value % scale == 0 && value / scale <= 255) {
      return {static_cast<std::uint8_t>(value / scale), index};
    }
  }
  throw std::invalid_argument(where(model) + ": cycle_period_us " + std::to_string(value) +
                              " cannot be written to 0x60C2 (value <= 255 in ms, 100 us, 10 us "
                              "or us)");
}

}  // namespace

void validate(const CspAxisModel& model) {
  if (!canopen::is_valid_node_id(model.node_id)) {
    throw std::invalid_argument(where(model) + ": node_id: expected 1..127, got " +
                                std::to_string(model.node_id));
  }
  if (model.unit != "m" && model.unit != "rad") {
    throw std::invalid_argument(where(model) + ": unit: expected \"m\" or \"rad\", got \"" +
                                model.unit + "\"");
  }
  require(std::isfinite(model.counts_per_unit) && model.counts_per_unit != 0.0, model,
          "counts_per_unit", "a finite non-zero value", model.counts_per_unit);
  require(std::isfinite(model.position_min) && std::isfinite(model.position_max) &&
              model.position_min < model.position_max,
          model, "position_max", "a finite value > position_min", model.position_max);
  require(std::isfinite(model.max_step_per_cycle) && model.max_step_per_cycle > 0.0, model,
          "max_step_per_cycle", "a finite value > 0", model.max_step_per_cycle);
  require(std::isfinite(model.max_following_error) && model.max_following_error > 0.0, model,
          "max_following_error", "a finite value > 0", model.max_following_error);
  require(model.following_error_cycles >= 1, model, "following_error_cycles", ">= 1",
          model.following_error_cycles);
  require(model.max_missing_tpdo_cycles >= 1, model, "max_missing_tpdo_cycles", ">= 1",
          model.max_missing_tpdo_cycles);
  require(model.answer_delay_cycles >= 1 && model.answer_delay_cycles < 8, model,
          "answer_delay_cycles", "1..7", model.answer_delay_cycles);
  require(model.heartbeat_timeout_ms > model.heartbeat_producer_ms, model, "heartbeat_timeout_ms",
          "more than heartbeat_producer_ms", model.heartbeat_timeout_ms);
  require(model.heartbeat_producer_ms > 0, model, "heartbeat_producer_ms", "> 0", 0);
  require(model.cycle_period_us > 0, model, "cycle_period_us", "> 0", 0);
  // Every position within the limits must be representable in the 32-bit target.
  for (const double limit : {model.position_min, model.position_max}) {
    const double counts = limit * model.counts_per_unit + model.zero_offset_counts;
    require(std::abs(counts) < 2147483647.0, model, "position limits",
            "limits within the drive's 32-bit position range at counts_per_unit", limit);
  }
  (void)interpolation_period(model);
}

CspAxis::CspAxis(const CspAxisModel& model)
    : model_(model),
      sdo_((validate(model), model.node_id)),
      heartbeat_(model.node_id, model.heartbeat_timeout_ms),
      emcy_(model.node_id),
      bringup_(model.node_id) {
  const canopen::PdoEntry rx[] = {{cia402::kControlwordIndex, 0, 16, false},
                                  {cia402::kTargetPositionIndex, 0, 32, true}};
  const canopen::PdoEntry tx[] = {{cia402::kStatuswordIndex, 0, 16, false},
                                  {cia402::kPositionActualIndex, 0, 32, true}};
  rpdo_ = canopen::make_pdo_mapping(where(model) + " RPDO1", canopen::kRpdoBase[0] + model.node_id,
                                    1, rx);
  tpdo_ = canopen::make_pdo_mapping(where(model) + " TPDO1", canopen::kTpdoBase[0] + model.node_id,
                                    1, tx);
}

std::vector<canopen::SdoWrite> CspAxis::configuration_writes() const {
  const auto [period_value, period_index] = interpolation_period(model_);
  std::vector<canopen::SdoWrite> writes = {
      {cia402::kModesOfOperationIndex, 0,
       static_cast<std::uint8_t>(cia402::kModeCyclicSynchronousPosition), 1,
       "0x6060 modes of operation = 8 (CSP)"},
      {cia402::kInterpolationPeriodIndex, 1, period_value, 1, "0x60C2:01 interpolation period"},
      {cia402::kInterpolationPeriodIndex, 2, static_cast<std::uint8_t>(period_index), 1,
       "0x60C2:02 interpolation period index"},
      {0x1017, 0, model_.heartbeat_producer_ms, 2, "0x1017 producer heartbeat time"},
  };
  for (const auto& write :
       canopen::pdo_configuration_writes(rpdo_, canopen::PdoDirection::kReceive, 1)) {
    writes.push_back(write);
  }
  for (const auto& write :
       canopen::pdo_configuration_writes(tpdo_, canopen::PdoDirection::kTransmit, 1)) {
    writes.push_back(write);
  }
  return writes;
}

std::int64_t CspAxis::to_counts(double position) const noexcept {
  return std::llround(position * model_.counts_per_unit) + model_.zero_offset_counts;
}

double CspAxis::to_position(std::int32_t counts) const noexcept {
  return static_cast<double>(static_cast<std::int64_t>(counts) - model_.zero_offset_counts) /
         model_.counts_per_unit;
}

bool CspAxis::on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept {
  if (frame.id == tpdo_.cob_id) {
    std::array<std::int64_t, 2> values{};
    if (canopen::decode_pdo(tpdo_, frame, values) != canopen::PdoStatus::kOk) {
      // A malformed TPDO is not an answer: it counts as missing, and update() says so.
      return true;
    }
    statusword_ = static_cast<std::uint16_t>(values[0]);
    actual_counts_ = static_cast<std::int32_t>(values[1]);
    tpdo_fresh_ = true;
    have_tpdo_ = true;
    return true;
  }
  if (emcy_.on_frame(frame)) return true;
  return heartbeat_.on_frame(frame, now_ns);
}

rt::Status CspAxis::fault(rt::Status status, AxisFault kind) noexcept {
  if (!faulted_) {  // the first fault is the cause; keep it
    reason_ = last_reason_;
    fault_kind_ = kind;
  }
  faulted_ = true;
  return status;
}

rt::Status CspAxis::update(std::int64_t now_ns, AxisFeedback& out) noexcept {
  const bool fresh = tpdo_fresh_;
  tpdo_fresh_ = false;
  out.fresh = fresh;
  out.statusword = statusword_;
  out.position_counts = actual_counts_;
  out.position = to_position(actual_counts_);
  out.state = have_tpdo_ ? cia402::decode_statusword(statusword_) : cia402::State::kUnknown;
  out.following_error = 0.0;
  if (faulted_) return rt::Status::kFault;

  if (emcy_.status() == rt::Status::kFault) {
    last_reason_.set("axis %s: %s", model_.name.c_str(), emcy_.fault_reason().text);
    return fault(rt::Status::kFault, AxisFault::kEmcy);
  }
  if (heartbeat_.check(now_ns) == rt::Status::kFault) {
    last_reason_.set("axis %s: %s", model_.name.c_str(), heartbeat_.fault_reason().text);
    return fault(rt::Status::kFault, heartbeat_.fault() == canopen::HeartbeatFault::kTimeout
                                         ? AxisFault::kHeartbeatLost
                                         : AxisFault::kNodeState);
  }
  if (!fresh) {
    ++missing_total_;
    if (++missing_cycles_ >= model_.max_missing_tpdo_cycles) {
      last_reason_.set("axis %s (node %u): TPDO missing for %d cycles", model_.name.c_str(),
                       model_.node_id, missing_cycles_);
      return fault(rt::Status::kFault, AxisFault::kMissingTpdo);
    }
    return rt::Status::kOk;
  }
  missing_cycles_ = 0;
  if ((statusword_ & cia402::statusword::kFault) != 0) {
    last_reason_.set("axis %s (node %u): drive reports %s (statusword 0x%04X)", model_.name.c_str(),
                     model_.node_id, cia402::to_string(out.state), statusword_);
    return fault(rt::Status::kFault, AxisFault::kDriveFault);
  }
  if (out.state != cia402::State::kOperationEnabled) {
    last_reason_.set("axis %s (node %u): drive left Operation enabled, now %s (statusword 0x%04X)",
                     model_.name.c_str(), model_.node_id, cia402::to_string(out.state),
                     statusword_);
    return fault(rt::Status::kFault, AxisFault::kLeftOperationEnabled);
  }
  if (armed_) {
    const std::uint64_t delay = static_cast<std::uint64_t>(model_.answer_delay_cycles);
    const double reference =
        sent_count_ >= delay ? sent_[(sent_count_ - delay) % kHistory] : sent_[0];
    out.following_error = reference - out.position;
    if (std::abs(out.following_error) > model_.max_following_error) {
      if (++following_cycles_ >= model_.following_error_cycles) {
        last_reason_.set("axis %s (node %u): following error %.6g %s beyond %.6g %s for %d cycles",
                         model_.name.c_str(), model_.node_id, out.following_error,
                         model_.unit.c_str(), model_.max_following_error, model_.unit.c_str(),
                         following_cycles_);
        return fault(rt::Status::kFault, AxisFault::kFollowingError);
      }
    } else {
      following_cycles_ = 0;
    }
  }
  return rt::Status::kOk;
}

can::CanFrame CspAxis::rpdo_frame(std::uint16_t controlword,
                                  std::int32_t target_counts) const noexcept {
  const std::array<std::int64_t, 2> values{controlword, target_counts};
  can::CanFrame frame;
  (void)canopen::encode_pdo(rpdo_, values, frame);
  return frame;
}

rt::Status CspAxis::check_command(double target) noexcept {
  const char* unit = model_.unit.c_str();
  if (!std::isfinite(target)) {
    last_reason_.set("axis %s: target is not finite; not sent", model_.name.c_str());
    return fault(rt::Status::kFault, AxisFault::kCommandRefused);
  }
  if (target < model_.position_min || target > model_.position_max) {
    last_reason_.set("axis %s: target %.6g %s outside [%.6g, %.6g] %s; not sent",
                     model_.name.c_str(), target, unit, model_.position_min, model_.position_max,
                     unit);
    return fault(rt::Status::kFault, AxisFault::kCommandRefused);
  }
  const double step = target - last_target_;
  if (std::abs(step) > model_.max_step_per_cycle) {
    last_reason_.set(
        "axis %s: step %.6g %s in one cycle (target %.6g %s from %.6g %s) exceeds the "
        "speed limit of %.6g %s per cycle; not sent",
        model_.name.c_str(), step, unit, target, unit, last_target_, unit,
        model_.max_step_per_cycle, unit);
    return fault(rt::Status::kFault, AxisFault::kCommandRefused);
  }
  return rt::Status::kOk;
}

rt::Status CspAxis::command(double target, can::CanFrame& frame) noexcept {
  if (check_command(target) != rt::Status::kOk) return rt::Status::kFault;
  const auto counts = static_cast<std::int32_t>(to_counts(target));
  frame = rpdo_frame(cia402::controlword::kCmdEnableOperation, counts);
  last_target_ = target;
  last_target_counts_ = counts;
  sent_[sent_count_ % kHistory] = target;
  ++sent_count_;
  return rt::Status::kOk;
}

can::CanFrame CspAxis::disable_frame() const noexcept {
  return rpdo_frame(cia402::controlword::kCmdDisableOperation, last_target_counts_);
}

can::CanFrame CspAxis::hold_frame() const noexcept {
  return rpdo_frame(cia402::controlword::kCmdEnableOperation, last_target_counts_);
}

void CspAxis::start_bringup(std::int64_t now_ns, const cia402::BringupOptions& options) {
  bringup_ = cia402::Bringup(model_.node_id, options);
  bringup_.start(now_ns);
  tpdo_fresh_ = false;
}

cia402::BringupStep CspAxis::bringup_step(std::int64_t now_ns, can::CanFrame& frame) noexcept {
  std::optional<std::uint16_t> statusword;
  if (tpdo_fresh_) statusword = statusword_;
  tpdo_fresh_ = false;
  const cia402::BringupStep step = bringup_.step(statusword, now_ns);
  // Target = actual while enabling, so that Operation enabled starts without a jump.
  frame = rpdo_frame(step.controlword, actual_counts_);
  last_target_counts_ = actual_counts_;
  return step;
}

void CspAxis::arm(std::int64_t now_ns) noexcept {
  last_target_ = to_position(actual_counts_);
  last_target_counts_ = actual_counts_;
  sent_.fill(last_target_);
  sent_count_ = static_cast<std::uint64_t>(model_.answer_delay_cycles);
  missing_cycles_ = 0;
  following_cycles_ = 0;
  // tpdo_fresh_ stays: a TPDO that came after the last bring-up step answers the last
  // configure SYNC, and the run's first cycle reads it.
  armed_ = true;
  heartbeat_.arm(now_ns);
}

std::optional<std::int32_t> CspAxis::actual_counts() const noexcept {
  if (!have_tpdo_) return std::nullopt;
  return actual_counts_;
}

}  // namespace moth::drivers
