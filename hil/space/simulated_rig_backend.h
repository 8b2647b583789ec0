#pragma once
// Back-end `direct`: plant/rig's devices stepped in-process without frames, one period per
// write() (the default `simulated` puts them behind CAN frames: frame_rig_backend.h). The X-Y
// + HEXA tables (TableServo) move first, then the slave arm follows its velocity command and the
// F/T sensor samples the grip between the hand and where the tables now hold it (SlaveRig), the
// order in which the hardware acts (plant/rig/slave_rig.h). It has ground truth: the tables'
// true response delay and the grip wrench before the sensor's errors.
#include "hil/space/rig_backend.h"
#include "plant/rig/slave_rig.h"
#include "plant/rig/table_servo.h"

namespace moth::hil {

struct SimulatedRigModel {
  plant::TableServoModel tables;
  plant::SlaveRigModel slave_rig;  // used when parts.slave_arm
};

class SimulatedRigBackend final : public RigBackend {
 public:
  SimulatedRigBackend(const SimulatedRigModel& model, const RigParts& parts);

  [[nodiscard]] const char* name() const noexcept override { return "direct"; }
  [[nodiscard]] const RigParts& parts() const noexcept override { return parts_; }
  [[nodiscard]] const RigLimits& limits() const noexcept override { return limits_; }
  void configure(const RigBackendSetup& setup) override;
  [[nodiscard]] rt::Status start(const RigCommand& first) noexcept override;
  [[nodiscard]] rt::Status write(const RigCommand& command) noexcept override;
  void read(RigMeasurement& out) const noexcept override;
  [[nodiscard]] RigHealth health() const noexcept override;
  [[nodiscard]] const char* fault_reason() const noexcept override { return fault_.text; }
  [[nodiscard]] const RigGroundTruth* ground_truth() const noexcept override { return &truth_; }
  [[nodiscard]] std::vector<std::string> identity() const override;  // rig_identity.cc

 private:
  SimulatedRigModel model_;
  RigParts parts_;
  RigLimits limits_;
  plant::TableServo servo_;
  plant::SlaveRig rig_;
  RigGroundTruth truth_;
  rt::FaultText fault_;
};

}  // namespace moth::hil
