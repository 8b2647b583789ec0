#pragma once
// executive: how a scenario runs, rt::ExecutiveConfig (without duration_s, a scenario key).
//   executive: {period_s: 0.001, clock: stepped|realtime, overrun_policy: skip|late,
//               log_every_n_cycles: 1, safe_stop_timeout_s: 2, concurrent_hardware: false,
//               rt: {lock_memory: true, priority: 80, cpu: -1, hardware_cpu: -1,
//                    stack_prefault_kB: 512, heap_reserve_MB: 64}}
// Every key is optional. The defaults are those of rt::ExecutiveConfig's member initialisers
// (rt/core/executive_config.h), read from `config` as given, never written here again.
#include "hil/config/reader.h"
#include "rt/core/executive_config.h"

namespace moth::hil::config {

// Overrides the fields of `config` that `map` gives.
void read_executive(Map& map, rt::ExecutiveConfig& config);

}  // namespace moth::hil::config
