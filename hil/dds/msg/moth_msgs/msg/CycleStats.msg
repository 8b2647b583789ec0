# The real-time executive's cycle timing, published once per statistics window.
# Wire form: hil/dds/idl/moth_msgs/msg/CycleStats.idl (moth_msgs::msg::dds_::CycleStats_).

# stamp: wall-clock time at the end of the window; frame_id: empty (not spatial).
std_msgs/Header header
# Cycles run since start, at the end of the window.
uint64 cycle
# Executive time at the end of the window [s] (cycle * period).
float64 time_s
# Wake-up latency (actual minus scheduled wake-up) over the window [ns].
int64 wakeup_latency_p50_ns
int64 wakeup_latency_p99_ns
int64 wakeup_latency_max_ns
# Cycles whose work ran past the next deadline, since start.
uint64 overruns
# Periods skipped by the 'skip' overrun policy, since start.
uint64 missed_slots
# Rows dropped because a consumer's ring was full (all consumers), since start.
uint64 rows_lost
