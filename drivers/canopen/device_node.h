#pragma once
// A CANopen device (server side) for the emulated rig: object dictionary, NMT slave, SDO
// server, heartbeat producer, EMCY producer, RPDOs latched at SYNC, TPDOs sent at SYNC, and
// (optionally) the CiA 402 drive state machine with the CSP objects. No physics: the emulator
// that owns the node supplies it through DeviceApplication::on_sync.
//
// Per SYNC (node operational): the RPDOs received since the last SYNC are written into the
// dictionary; the latched controlword drives the 402 state machine; the application runs
// (latched targets in, actual values out); the statusword is updated; the TPDOs whose
// transmission type is due are sent (or deferred, for a device that spans several buses and
// steps its physics only once it has seen the SYNC on all of them).
//
// Allocation-free after construction; time is passed in.
#include <array>
#include <cstdint>

#include "drivers/can/transport.h"
#include "drivers/canopen/cia402.h"
#include "drivers/canopen/emcy.h"
#include "drivers/canopen/heartbeat.h"
#include "drivers/canopen/nmt.h"
#include "drivers/canopen/object_dictionary.h"
#include "drivers/canopen/pdo.h"
#include "drivers/canopen/pdo_config.h"
#include "drivers/canopen/sdo_server.h"
#include "drivers/canopen/sync.h"

namespace moth::drivers::canopen {

inline constexpr int kDevicePdoCount = 4;

struct DeviceNodeConfig {
  std::uint8_t node_id = 1;
  std::uint32_t device_type = 0x00020192;  // 0x1000: CiA 402, servo drive
  std::uint16_t heartbeat_ms = 100;        // 0x1017 at power on
  bool cia402 = true;                      // add the 402 objects and run the drive state machine
  // Power-on PDO configuration (what 0x14xx/0x16xx/0x18xx/0x1Axx hold before the master writes
  // them). A PDO with entry_count 0 starts disabled. With cia402 and no mapping given, RPDO1 is
  // controlword + target position and TPDO1 statusword + position actual (CAN.md's profile).
  std::array<PdoMapping, kDevicePdoCount> rpdo{};
  std::array<PdoMapping, kDevicePdoCount> tpdo{};
};

class DeviceNode;

class DeviceApplication {
 public:
  virtual ~DeviceApplication() = default;
  // At SYNC `counter`, after the RPDOs are latched and the controlword applied. Read targets
  // from the dictionary (or the typed helpers), write actual values. Return false to defer the
  // TPDOs: the owner calls DeviceNode::send_tpdos() when its physics has stepped.
  virtual bool on_sync(std::uint8_t counter, DeviceNode& node) = 0;
};

class DeviceNode {
 public:
  // Builds the dictionary (throws std::invalid_argument on a bad config). The node stays in
  // Initialisation until power_on(). Frames go out on `transport`.
  DeviceNode(const DeviceNodeConfig& config, can::Transport& transport);
  DeviceNode(const DeviceNode&) = delete;
  DeviceNode& operator=(const DeviceNode&) = delete;

  // Configure time: add manufacturer or profile objects before power_on() (adding may move
  // the entries: take pointers to them only after power_on()).
  ObjectDictionary& dictionary() { return dictionary_; }
  const ObjectDictionary& dictionary() const { return dictionary_; }
  void set_application(DeviceApplication* application) { application_ = application; }

  // Finishes Initialisation: Pre-operational, boot-up message sent.
  void power_on(std::int64_t now_ns) noexcept;
  // One received frame (a device sharing a transport with others is fed by its owner).
  void on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept;
  // Receives everything waiting on the transport, then polls (a node with its own endpoint).
  void service(std::int64_t now_ns) noexcept;
  // Time-driven work: the heartbeat.
  void poll(std::int64_t now_ns) noexcept;

  void send_tpdos() noexcept;
  // Sends an EMCY and sets the error register (0x1001). A non-zero code on a 402 node also
  // puts the drive into Fault reaction active.
  void raise_emcy(const EmcyMessage& message) noexcept;

  [[nodiscard]] std::uint8_t node_id() const noexcept { return config_.node_id; }
  [[nodiscard]] NmtState nmt_state() const noexcept { return nmt_.state(); }
  [[nodiscard]] cia402::DriveStateMachine& drive() noexcept { return drive_; }
  // Fault injection / a drive that refuses commands: while held, controlwords are ignored.
  void hold_drive_state(bool hold) noexcept { hold_drive_state_ = hold; }
  // Fault injection (plant/devices' emulated faults): the heartbeat producer stops (as if
  // 0x1017 were 0); the TPDOs are no longer sent; the drive enters Fault without an EMCY (its
  // statusword shows it from now on).
  void stop_heartbeat() noexcept { heartbeat_.start(0, 0); }
  void suppress_tpdos(bool suppress) noexcept { suppress_tpdos_ = suppress; }
  void raise_drive_fault() noexcept;
  [[nodiscard]] std::uint8_t last_sync_counter() const noexcept { return sync_.last_counter(); }
  [[nodiscard]] std::uint64_t skipped_syncs() const noexcept { return sync_.skipped_total(); }
  [[nodiscard]] std::uint64_t rpdo_length_errors() const noexcept { return rpdo_length_errors_; }
  [[nodiscard]] std::uint64_t send_failures() const noexcept { return send_failures_; }

  // Typed access to the CSP objects (402 nodes).
  [[nodiscard]] std::int32_t target_position() const noexcept;
  [[nodiscard]] std::uint16_t controlword() const noexcept;
  void set_position_actual(std::int32_t counts) noexcept;
  // The PDO mapping in effect (read from the dictionary when the node became operational).
  [[nodiscard]] const PdoMapping& rpdo_mapping(int i) const { return rpdo_[i].mapping; }
  [[nodiscard]] const PdoMapping& tpdo_mapping(int i) const { return tpdo_[i].mapping; }

 private:
  struct Pdo {
    PdoMapping mapping;
    bool valid = false;
    std::array<OdEntry*, kMaxPdoEntries> objects{};
    std::array<std::int64_t, kMaxPdoEntries> pending{};
    bool has_pending = false;
    std::uint8_t sync_count = 0;
  };

  void build_dictionary();
  void resolve_objects() noexcept;
  void add_pdo_objects(int i, PdoDirection direction, const PdoMapping& mapping);
  std::uint32_t check_write(const OdEntry& entry, std::uint32_t value) const;
  void load_pdos() noexcept;
  void load_pdo(Pdo& pdo, std::uint16_t comm_index, std::uint16_t map_index) noexcept;
  void on_sync(std::uint8_t counter) noexcept;
  void apply_controlword(std::uint16_t cw) noexcept;
  void update_statusword() noexcept;
  void send(const can::CanFrame& frame) noexcept;
  void reset_communication(std::int64_t now_ns) noexcept;

  DeviceNodeConfig config_;
  can::Transport& transport_;
  ObjectDictionary dictionary_;
  NmtSlave nmt_;
  SdoServer sdo_;
  HeartbeatProducer heartbeat_;
  SyncConsumer sync_;
  cia402::DriveStateMachine drive_;
  DeviceApplication* application_ = nullptr;
  std::array<Pdo, kDevicePdoCount> rpdo_{};
  std::array<Pdo, kDevicePdoCount> tpdo_{};
  OdEntry* controlword_ = nullptr;
  OdEntry* statusword_ = nullptr;
  OdEntry* target_position_ = nullptr;
  OdEntry* position_actual_ = nullptr;
  OdEntry* error_register_ = nullptr;
  OdEntry* heartbeat_time_ = nullptr;
  OdEntry* mode_ = nullptr;
  OdEntry* mode_display_ = nullptr;
  bool hold_drive_state_ = false;
  bool suppress_tpdos_ = false;
  std::uint64_t rpdo_length_errors_ = 0;
  std::uint64_t send_failures_ = 0;
};

}  // namespace moth::drivers::canopen
