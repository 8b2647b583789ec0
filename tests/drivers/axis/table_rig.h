#pragma once
// Tables (axes owned by the table under test) against test drives on one in-process bus, in
// the run's cycle order (see axis_test_harness.h).
#include <array>
#include <vector>

#include "drivers/axis/axis_configure.h"
#include "drivers/axis/csp_axis.h"
#include "drivers/canopen/sync.h"
#include "tests/drivers/canopen/canopen_test_rig.h"

namespace moth::drivers::test {

class TableRig {
 public:
  explicit TableRig(std::vector<CspAxis*> axes) : rig_(node_ids(axes)), axes_(std::move(axes)) {
    rig_.power_on();
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      rig_.node(i).set_position_actual(axes_[i]->model().zero_offset_counts);
    }
  }

  void configure(const AxisConfigureOptions& options = {}) {
    std::array<AxisBus, 1> buses{AxisBus{&rig_.master(), &sync_, axes_, {}}};
    configure_axes(buses, rig_, options);
  }

  // SYNC, then every received frame to `on_frame` (the table).
  template <typename OnFrame>
  void begin_cycle(OnFrame&& on_frame) {
    rig_.advance(1'000'000);
    (void)rig_.master().send(std::array{sync_.next_frame()});
    for (const can::CanFrame& frame : canopen::test::drain_all(rig_.master())) {
      on_frame(frame, rig_.now_ns());
    }
  }
  // Sends the commands, then the devices answer the SYNC.
  template <std::size_t N>
  void end_cycle(const std::array<can::CanFrame, N>* frames) {
    if (frames != nullptr) (void)rig_.master().send(*frames);
    rig_.service_devices();
  }

  canopen::test::InProcessRig& rig() { return rig_; }

 private:
  static std::vector<std::uint8_t> node_ids(const std::vector<CspAxis*>& axes) {
    std::vector<std::uint8_t> ids;
    for (const CspAxis* axis : axes) ids.push_back(axis->node_id());
    return ids;
  }

  canopen::test::InProcessRig rig_;
  canopen::SyncProducer sync_;
  std::vector<CspAxis*> axes_;
};

}  // namespace moth::drivers::test
