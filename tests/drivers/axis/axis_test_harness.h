#pragma once
// CSP axes against test drives on an in-process bus, in the run's cycle order: SYNC k, the
// TPDOs answering SYNC k-1, update, command (RPDO), then the devices answer SYNC k.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <vector>

#include "drivers/axis/axis_configure.h"
#include "drivers/axis/csp_axis.h"
#include "drivers/canopen/sync.h"
#include "rt/core/status.h"
#include "tests/drivers/canopen/canopen_test_rig.h"

namespace moth::drivers::test {

inline constexpr std::int64_t kMs = 1'000'000;

inline CspAxisModel linear_model(const char* name, std::uint8_t node) {
  CspAxisModel model;
  model.name = name;
  model.node_id = node;
  model.unit = "m";
  model.counts_per_unit = 1'000'000.0;  // 1 um per count
  model.zero_offset_counts = 1000;
  model.position_min = -0.2;
  model.position_max = 0.2;
  model.max_step_per_cycle = 0.5e-3;  // 0.5 m/s at 1 kHz
  model.max_following_error = 0.2e-3;
  model.following_error_cycles = 3;
  model.max_missing_tpdo_cycles = 3;
  return model;
}

class AxisRig {
 public:
  explicit AxisRig(std::vector<CspAxisModel> models) : rig_(node_ids(models)) {
    for (const CspAxisModel& model : models) axes_.push_back(std::make_unique<CspAxis>(model));
    rig_.power_on();
    // The drives start at position 0 m (their zero offset in counts).
    for (std::size_t i = 0; i < models.size(); ++i) {
      rig_.node(i).set_position_actual(models[i].zero_offset_counts);
    }
  }

  void configure(const AxisConfigureOptions& options = {}) {
    AxisBus bus{&rig_.master(), &sync_, {}, {}};
    for (auto& axis : axes_) bus.axes.push_back(axis.get());
    std::array<AxisBus, 1> buses{bus};
    configure_axes(buses, rig_, options);
  }

  // One run cycle; targets[i] for axis i (nullptr: the axis sends nothing this cycle).
  // Returns the frames the master sent after SYNC (the RPDOs).
  std::vector<rt::Status> cycle(const std::vector<double>& targets,
                                std::vector<AxisFeedback>& feedback) {
    rig_.advance(kMs);
    can::CanFrame sync = sync_.next_frame();
    EXPECT_EQ(rig_.master().send(std::array{sync}).count, 1u);
    const std::int64_t now = rig_.now_ns();
    for (const can::CanFrame& frame : canopen::test::drain_all(rig_.master())) {
      for (auto& axis : axes_) {
        if (axis->on_frame(frame, now)) break;
      }
    }
    feedback.resize(axes_.size());
    std::vector<rt::Status> status(axes_.size(), rt::Status::kOk);
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      status[i] = axes_[i]->update(now, feedback[i]);
      if (i < targets.size()) {
        can::CanFrame frame;
        if (axes_[i]->command(targets[i], frame) == rt::Status::kOk) {
          EXPECT_EQ(rig_.master().send(std::array{frame}).count, 1u);
        } else {
          status[i] = rt::Status::kFault;
        }
      }
    }
    rig_.service_devices();
    return status;
  }

  CspAxis& axis(std::size_t i) { return *axes_[i]; }
  canopen::test::InProcessRig& rig() { return rig_; }
  canopen::SyncProducer& sync() { return sync_; }

 private:
  static std::vector<std::uint8_t> node_ids(const std::vector<CspAxisModel>& models) {
    std::vector<std::uint8_t> ids;
    for (const CspAxisModel& model : models) ids.push_back(model.node_id);
    return ids;
  }

  canopen::test::InProcessRig rig_;
  canopen::SyncProducer sync_;
  std::vector<std::unique_ptr<CspAxis>> axes_;
};

}  // namespace moth::drivers::test
