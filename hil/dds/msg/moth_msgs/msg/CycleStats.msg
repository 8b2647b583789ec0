# The real-time executive's cycle timing, published once per statistics window.
# Wire form: hil/dds/idl/moth_msgs/msg/CycleStats.idl (moth_msgs::msg::dds_::CycleStats_).

# Published on /moth/executive/cycle_stats (10 Hz of executive time by default).
# stamp: the executive's cycle time; frame_id: empty (not spatial).
std_msgs/Header header
# Cycles run since start, at the stamp.
uint64 cycle
# Executive time at the stamp [s] (cycle * period).
float64 time_s
# Wake-up latency (actual minus scheduled wake-up) since start [ns] (0 in stepped runs).
int64 wakeup_latency_p50_ns
int64 wakeup_latency_p99_ns
int64 wakeup_latency_max_ns
# Cycles whose work ran past the next deadline, since start.
uint64 overruns
# Periods skipped by the 'skip' overrun policy, since start.
uint64 missed_slots
# Snapshots the DDS publisher lost because its ring was full, since start (must stay 0).
uint64 rows_lost
