#include "drivers/canopen/device_node.h"

#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"
#include "drivers/canopen/sdo_abort.h"

namespace moth::drivers::canopen {

namespace {

bool is_mapping_index(std::uint16_t index) {
  return (index >= 0x1600 && index < 0x1600 + kDevicePdoCount) ||
         (index >= 0x1A00 && index < 0x1A00 + kDevicePdoCount);
}

bool is_communication_index(std::uint16_t index) {
  return (index >= 0x1400 && index < 0x1400 + kDevicePdoCount) ||
         (index >= 0x1800 && index < 0x1800 + kDevicePdoCount);
}

PdoMapping default_402_rpdo(std::uint8_t node) {
  const PdoEntry entries[] = {{cia402::kControlwordIndex, 0, 16, false},
                              {cia402::kTargetPositionIndex, 0, 32, true}};
  return make_pdo_mapping("RPDO1", kRpdoBase[0] + node, 1, entries);
}

PdoMapping default_402_tpdo(std::uint8_t node) {
  const PdoEntry entries[] = {{cia402::kStatuswordIndex, 0, 16, false},
                              {cia402::kPositionActualIndex, 0, 32, true}};
  return make_pdo_mapping("TPDO1", kTpdoBase[0] + node, 1, entries);
}

}  // namespace

DeviceNode::DeviceNode(const DeviceNodeConfig& config, can::Transport& transport)
    : config_(config),
      transport_(transport),
      nmt_(config.node_id),
      sdo_(config.node_id, dictionary_),
      heartbeat_(config.node_id) {
  if (config_.cia402 && config_.rpdo[0].entry_count == 0 && config_.tpdo[0].entry_count == 0) {
    config_.rpdo[0] = default_402_rpdo(config_.node_id);
    config_.tpdo[0] = default_402_tpdo(config_.node_id);
  }
  build_dictionary();
  dictionary_.set_write_check(
      [this](const OdEntry& entry, std::uint32_t value) { return check_write(entry, value); });
}

void DeviceNode::add_pdo_objects(int i, PdoDirection direction, const PdoMapping& mapping) {
  const std::uint16_t comm = pdo_communication_index(direction, i + 1);
  const std::uint16_t map = pdo_mapping_index(direction, i + 1);
  const std::uint32_t base = direction == PdoDirection::kReceive ? kRpdoBase[i] : kTpdoBase[i];
  const bool used = mapping.entry_count > 0;
  const std::uint32_t cob_id = used ? mapping.cob_id : (base + config_.node_id) | kPdoCobIdInvalid;
  dictionary_.add({comm, 0, 1, OdAccess::kConst, false, false, 2, "highest sub-index"});
  dictionary_.add({comm, 1, 4, OdAccess::kReadWrite, false, false, cob_id, "COB-ID"});
  dictionary_.add({comm, 2, 1, OdAccess::kReadWrite, false, false,
                   used ? mapping.transmission_type : 1u, "transmission type"});
  dictionary_.add({map, 0, 1, OdAccess::kReadWrite, false, false, mapping.entry_count,
                   "number of mapped objects"});
  for (std::uint8_t s = 1; s <= kMaxPdoEntries; ++s) {
    const std::uint32_t word = s <= mapping.entry_count ? mapping.entries[s - 1].mapping_word() : 0;
    dictionary_.add({map, s, 4, OdAccess::kReadWrite, false, false, word, "mapped object"});
  }
}

void DeviceNode::build_dictionary() {
  dictionary_.add(
      {0x1000, 0, 4, OdAccess::kConst, false, false, config_.device_type, "device type"});
  dictionary_.add({0x1001, 0, 1, OdAccess::kReadOnly, false, false, 0, "error register"});
  dictionary_.add({0x1017, 0, 2, OdAccess::kReadWrite, false, false, config_.heartbeat_ms,
                   "producer heartbeat time"});
  dictionary_.add({0x1019, 0, 1, OdAccess::kConst, false, false, kSyncCounterOverflow,
                   "synchronous counter overflow value"});
  for (int i = 0; i < kDevicePdoCount; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    validate(config_.rpdo[idx],
             "node " + std::to_string(config_.node_id) + " RPDO" + std::to_string(i + 1));
    validate(config_.tpdo[idx],
             "node " + std::to_string(config_.node_id) + " TPDO" + std::to_string(i + 1));
    add_pdo_objects(i, PdoDirection::kReceive, config_.rpdo[idx]);
    add_pdo_objects(i, PdoDirection::kTransmit, config_.tpdo[idx]);
  }
  if (config_.cia402) {
    dictionary_.add(
        {cia402::kControlwordIndex, 0, 2, OdAccess::kReadWrite, true, false, 0, "controlword"});
    dictionary_.add({cia402::kStatuswordIndex, 0, 2, OdAccess::kReadOnly, true, false,
                     drive_.statusword(), "statusword"});
    dictionary_.add({cia402::kModesOfOperationIndex, 0, 1, OdAccess::kReadWrite, true, true, 0,
                     "modes of operation"});
    dictionary_.add({cia402::kModesOfOperationDisplayIndex, 0, 1, OdAccess::kReadOnly, true, true,
                     0, "modes of operation display"});
    dictionary_.add({cia402::kPositionActualIndex, 0, 4, OdAccess::kReadOnly, true, true, 0,
                     "position actual value"});
    dictionary_.add({cia402::kTargetPositionIndex, 0, 4, OdAccess::kReadWrite, true, true, 0,
                     "target position"});
    dictionary_.add({cia402::kInterpolationPeriodIndex, 0, 1, OdAccess::kConst, false, false, 2,
                     "highest sub-index"});
    dictionary_.add({cia402::kInterpolationPeriodIndex, 1, 1, OdAccess::kReadWrite, false, false, 1,
                     "interpolation time period value"});
    dictionary_.add({cia402::kInterpolationPeriodIndex, 2, 1, OdAccess::kReadWrite, false, true,
                     static_cast<std::uint8_t>(-3), "interpolation time index"});
    dictionary_.add(
        {0x6502, 0, 4, OdAccess::kReadOnly, false, false, 1u << 7, "supported drive modes (CSP)"});
  }
  resolve_objects();
}

void DeviceNode::resolve_objects() noexcept {
  // Pointers into the dictionary: taken again whenever objects may have been added.
  error_register_ = dictionary_.find(0x1001, 0);
  controlword_ = dictionary_.find(cia402::kControlwordIndex, 0);
  statusword_ = dictionary_.find(cia402::kStatuswordIndex, 0);
  target_position_ = dictionary_.find(cia402::kTargetPositionIndex, 0);
  position_actual_ = dictionary_.find(cia402::kPositionActualIndex, 0);
  mode_ = dictionary_.find(cia402::kModesOfOperationIndex, 0);
  mode_display_ = dictionary_.find(cia402::kModesOfOperationDisplayIndex, 0);
  heartbeat_time_ = dictionary_.find(0x1017, 0);
}

std::uint32_t DeviceNode::check_write(const OdEntry& entry, std::uint32_t value) const {
  if (is_mapping_index(entry.index)) {
    if (nmt_.state() == NmtState::kOperational) return sdo_abort::kDeviceState;
    const bool receive = entry.index < 0x1A00;
    if (entry.subindex == 0) {
      if (value > kMaxPdoEntries) return sdo_abort::kValueTooHigh;
      unsigned bits = 0;
      for (std::uint8_t s = 1; s <= value; ++s) {
        bits += dictionary_.find(entry.index, s)->value & 0xFF;
      }
      return bits > 64 ? sdo_abort::kPdoLength : 0;
    }
    if (value == 0) return 0;
    const auto index = static_cast<std::uint16_t>(value >> 16);
    const auto subindex = static_cast<std::uint8_t>(value >> 8);
    const unsigned bits = value & 0xFF;
    const OdEntry* object = dictionary_.find(index, subindex);
    if (object == nullptr) return sdo_abort::kNoObject;
    if (!object->pdo_mappable) return sdo_abort::kNotMappable;
    if (receive ? !object->writable() : !object->readable()) return sdo_abort::kNotMappable;
    if (bits != 8u * object->size_bytes) return sdo_abort::kParameterIncompatible;
    return 0;
  }
  if (is_communication_index(entry.index)) {
    if (entry.subindex == 1 && (value & 0x3FFFF800u) != 0) return sdo_abort::kInvalidValue;
    if (entry.subindex == 2 && (value == 0 || (value > 240 && value < 254))) {
      return sdo_abort::kInvalidValue;
    }
    // CiA 301: the PDO must be disabled (COB-ID bit 31) while its parameters change, and in
    // Operational the mapping is in use.
    if (nmt_.state() == NmtState::kOperational) return sdo_abort::kDeviceState;
    return 0;
  }
  if (config_.cia402 && entry.index == cia402::kModesOfOperationIndex) {
    const auto mode = static_cast<std::int8_t>(value);
    return mode == 0 || mode == cia402::kModeCyclicSynchronousPosition ? 0
                                                                       : sdo_abort::kInvalidValue;
  }
  if (config_.cia402 && entry.index == cia402::kInterpolationPeriodIndex && entry.subindex == 2) {
    const auto exponent = static_cast<std::int8_t>(value);
    return exponent >= -6 && exponent <= -3 ? 0 : sdo_abort::kInvalidValue;
  }
  return 0;
}

void DeviceNode::load_pdo(Pdo& pdo, std::uint16_t comm_index, std::uint16_t map_index) noexcept {
  const std::uint32_t cob_id = dictionary_.find(comm_index, 1)->value;
  pdo.mapping = PdoMapping{};
  pdo.mapping.cob_id = cob_id & can::kStandardIdMask;
  pdo.mapping.transmission_type = static_cast<std::uint8_t>(dictionary_.find(comm_index, 2)->value);
  const auto count = static_cast<std::uint8_t>(dictionary_.find(map_index, 0)->value);
  pdo.valid = (cob_id & kPdoCobIdInvalid) == 0 && count > 0;
  pdo.has_pending = false;
  pdo.sync_count = 0;
  for (std::uint8_t s = 1; s <= count && s <= kMaxPdoEntries; ++s) {
    const std::uint32_t word = dictionary_.find(map_index, s)->value;
    OdEntry* object = dictionary_.find(static_cast<std::uint16_t>(word >> 16),
                                       static_cast<std::uint8_t>(word >> 8));
    if (object == nullptr) {  // the write check refuses this; a power-on default may not
      pdo.valid = false;
      return;
    }
    pdo.mapping.entries[s - 1] = {object->index, object->subindex,
                                  static_cast<std::uint8_t>(word & 0xFF), object->is_signed};
    pdo.objects[s - 1] = object;
  }
  pdo.mapping.entry_count = count;
}

void DeviceNode::load_pdos() noexcept {
  for (int i = 0; i < kDevicePdoCount; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    load_pdo(rpdo_[idx], pdo_communication_index(PdoDirection::kReceive, i + 1),
             pdo_mapping_index(PdoDirection::kReceive, i + 1));
    load_pdo(tpdo_[idx], pdo_communication_index(PdoDirection::kTransmit, i + 1),
             pdo_mapping_index(PdoDirection::kTransmit, i + 1));
  }
}

void DeviceNode::send(const can::CanFrame& frame) noexcept {
  if (transport_.send({&frame, 1}).count != 1) ++send_failures_;
}

void DeviceNode::power_on(std::int64_t now_ns) noexcept {
  resolve_objects();
  drive_.reset();
  drive_.advance();  // initialisation done: Switch on disabled
  update_statusword();
  reset_communication(now_ns);
}

void DeviceNode::reset_communication(std::int64_t now_ns) noexcept {
  load_pdos();
  send(nmt_.boot());
  heartbeat_.start(static_cast<std::uint16_t>(heartbeat_time_->value), now_ns);
}

void DeviceNode::apply_controlword(std::uint16_t cw) noexcept {
  if (!config_.cia402 || hold_drive_state_) return;
  drive_.apply_controlword(cw);
}

void DeviceNode::update_statusword() noexcept {
  if (statusword_ == nullptr) return;
  std::uint16_t extra = 0;
  if (drive_.operation_enabled()) extra |= cia402::statusword::kFollowingCommand;
  statusword_->value = drive_.statusword(extra);
}

void DeviceNode::on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept {
  if (frame.extended || frame.error) return;
  if (frame.id == kNmtCobId) {
    const NmtState before = nmt_.state();
    if (!nmt_.on_frame(frame)) return;
    if (const std::optional<NmtCommand> reset = nmt_.take_reset_request()) {
      if (*reset == NmtCommand::kResetNode && config_.cia402) {
        drive_.reset();
        drive_.advance();
        update_statusword();
      }
      reset_communication(now_ns);
    } else if (nmt_.state() == NmtState::kOperational && before != NmtState::kOperational) {
      load_pdos();
    }
    return;
  }
  if (nmt_.initialising()) return;
  if (frame.id == kSyncCobId) {
    const SyncEvent event = sync_.on_frame(frame);
    if (event.is_sync && nmt_.state() == NmtState::kOperational) on_sync(event.counter);
    return;
  }
  if (frame.id == kSdoRxBase + config_.node_id) {
    if (nmt_.state() == NmtState::kStopped) return;
    const std::uint16_t index = get_u16(&frame.data[1]);
    const std::uint8_t subindex = frame.data[3];
    if (const std::optional<can::CanFrame> answer = sdo_.on_frame(frame)) {
      send(*answer);
      const bool written = (frame.data[0] >> 5) == 1 && answer->data[0] == 0x60;
      if (written && index == 0x1017 && subindex == 0) {
        heartbeat_.start(static_cast<std::uint16_t>(heartbeat_time_->value), now_ns);
      }
      if (written && controlword_ != nullptr && index == cia402::kControlwordIndex) {
        apply_controlword(static_cast<std::uint16_t>(controlword_->value));
        update_statusword();
      }
      if (written && mode_ != nullptr && index == cia402::kModesOfOperationIndex) {
        mode_display_->value = mode_->value;
      }
    }
    return;
  }
  if (nmt_.state() != NmtState::kOperational) return;
  for (Pdo& pdo : rpdo_) {
    if (!pdo.valid || frame.id != pdo.mapping.cob_id) continue;
    const PdoStatus status =
        decode_pdo(pdo.mapping, frame, {pdo.pending.data(), pdo.mapping.entry_count});
    if (status != PdoStatus::kOk) {
      ++rpdo_length_errors_;  // CiA 301: not processed (a real device sends EMCY 0x8210)
      return;
    }
    if (pdo.mapping.transmission_type >= 254) {  // asynchronous: takes effect at once
      for (std::size_t i = 0; i < pdo.mapping.entry_count; ++i) {
        pdo.objects[i]->value = static_cast<std::uint32_t>(pdo.pending[i]);
      }
    } else {
      pdo.has_pending = true;
    }
    return;
  }
}

void DeviceNode::on_sync(std::uint8_t counter) noexcept {
  for (Pdo& pdo : rpdo_) {
    if (!pdo.valid || !pdo.has_pending) continue;
    for (std::size_t i = 0; i < pdo.mapping.entry_count; ++i) {
      pdo.objects[i]->value = static_cast<std::uint32_t>(pdo.pending[i]);
    }
    pdo.has_pending = false;
  }
  if (config_.cia402) {
    apply_controlword(static_cast<std::uint16_t>(controlword_->value));
    drive_.advance();
    update_statusword();
  }
  bool send_now = true;
  if (application_ != nullptr) send_now = application_->on_sync(counter, *this);
  if (config_.cia402) update_statusword();
  if (send_now) send_tpdos();
}

void DeviceNode::send_tpdos() noexcept {
  if (suppress_tpdos_) return;
  for (Pdo& pdo : tpdo_) {
    if (!pdo.valid || pdo.mapping.transmission_type > 240) continue;
    if (++pdo.sync_count < pdo.mapping.transmission_type) continue;
    pdo.sync_count = 0;
    std::array<std::int64_t, kMaxPdoEntries> values{};
    for (std::size_t i = 0; i < pdo.mapping.entry_count; ++i) values[i] = pdo.objects[i]->as_int();
    can::CanFrame frame;
    if (encode_pdo(pdo.mapping, {values.data(), pdo.mapping.entry_count}, frame) ==
        PdoStatus::kOk) {
      send(frame);
    }
  }
}

void DeviceNode::raise_emcy(const EmcyMessage& message) noexcept {
  error_register_->value = message.error_register;
  if (message.error_code != 0 && config_.cia402) {
    drive_.raise_fault();
    update_statusword();
  }
  send(make_emcy_frame(config_.node_id, message));
}

void DeviceNode::raise_drive_fault() noexcept {
  if (!config_.cia402) return;
  drive_.raise_fault();
  update_statusword();
}

void DeviceNode::service(std::int64_t now_ns) noexcept {
  std::array<can::CanFrame, 16> frames{};
  for (;;) {
    const can::IoResult got = transport_.receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) on_frame(frames[i], now_ns);
    if (got.count < frames.size()) break;
  }
  poll(now_ns);
}

void DeviceNode::poll(std::int64_t now_ns) noexcept {
  if (nmt_.initialising()) return;
  if (const std::optional<can::CanFrame> beat = heartbeat_.poll(now_ns, nmt_.state())) {
    send(*beat);
  }
}

std::int32_t DeviceNode::target_position() const noexcept {
  return target_position_ != nullptr ? static_cast<std::int32_t>(target_position_->value) : 0;
}

std::uint16_t DeviceNode::controlword() const noexcept {
  return controlword_ != nullptr ? static_cast<std::uint16_t>(controlword_->value) : 0;
}

void DeviceNode::set_position_actual(std::int32_t counts) noexcept {
  if (position_actual_ != nullptr) position_actual_->value = static_cast<std::uint32_t>(counts);
}

}  // namespace moth::drivers::canopen
