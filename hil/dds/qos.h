#pragma once
// The two QoS profiles moth publishes with, chosen so ROS 2 tools (ros2 topic echo, PlotJuggler,
// Foxglove) match them with their defaults:
//   state streams (wrench, pose, joint states, cycle stats): BEST_EFFORT, KEEP_LAST 1, VOLATILE.
//     A late sample is worth nothing once the next cycle's is out; a reliable writer could make
//     the publishing thread wait for a slow reader.
//   status, events and faults: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST depth. A tool that starts
//     later still gets the last state/fault ("latched" in ROS terms).
// Both pin the data representation to XCDR1 (plain CDR), the only one rmw_cyclonedds speaks.
// The functions return a new dds_qos_t the caller owns: release it with dds_delete_qos, or hold
// it in a UniqueQos.

#include <dds/dds.h>

#include <cstdint>
#include <memory>

namespace moth::hil::dds {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using UniqueQos = std::unique_ptr<dds_qos_t, QosDeleter>;

// BEST_EFFORT, KEEP_LAST 1, VOLATILE, XCDR1.
dds_qos_t* state_stream_qos();

// RELIABLE, TRANSIENT_LOCAL, KEEP_LAST history_depth, XCDR1. Topics are keyless, so the depth
// is how many past samples a late-joining reader receives. Throws std::invalid_argument for a
// depth below 1.
dds_qos_t* status_qos(int32_t history_depth = 1);

}  // namespace moth::hil::dds
