#pragma once
// Which rig a table delay belongs to.
//
// The delay that the compensation predicts over (thesis "Massive Object Transportation by
// Robots", §2.2: the motion tables' response delay) is a property of the tables' drives and of the
// path the commands take to them. A delay file identified on one rig is silently wrong on
// another: with slower tables and a stale file the compensated CoR came out at 1.09 instead of
// 1 and nothing said why. So the calibration writes the rig's identity into the file it writes
// (config/rig/table-delay.yaml: rig_backend, rig_hash, rig), and every scenario that reads the
// file through `compensation.delay_from` compares it with its own rig and warns (console and
// summary.json) when they differ; `moth run --refuse-rig-mismatch` refuses to start instead.
//
// The identity is what the back-end knows of the response: the back-end kind, the cycle period,
// the frames' latency, the drives' scalings, the HEXA's geometry, the bus layout, the CAN
// interfaces, and for an emulated rig the tables' servo models. A real drive's own tuning is not
// visible to moth: after retuning a drive, run the calibration again.
#include <string>
#include <vector>

#include "hil/config/table_delay_file.h"
#include "hil/scenario/scenario.h"
#include "hil/space/rig_backend.h"

namespace moth::hil {

struct RigIdentity {
  std::string backend;               // the `rig.backend` value
  std::vector<std::string> entries;  // "key=value", the period first
};

[[nodiscard]] RigIdentity rig_identity(const RigBackend& rig, double period_s);
// FNV-1a (64 bit) over the backend and every entry: 16 hex digits.
[[nodiscard]] std::string rig_hash(const RigIdentity& identity);

// Writes the identity into a record the calibration is about to write.
void stamp_rig(const RigIdentity& identity, config::TableDelayRecord& record);

// The warning key of a delay record that does not match the run's rig.
inline constexpr const char* kDelayRecordRigMismatch = "delay_record_rig_mismatch";

// Compares the rig a delay file was identified on (`record`, read from `path`) with this run's;
// a difference, or a file that records no rig, becomes a scenario warning naming what differs.
void check_delay_record(const config::TableDelayRecord& record, const std::string& path,
                        const RigIdentity& run, Scenario& out);

}  // namespace moth::hil
