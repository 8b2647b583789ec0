# The executive's state machine, published on every transition (RELIABLE, TRANSIENT_LOCAL: a
# tool started later still gets the current state).
# Wire form: hil/dds/idl/moth_msgs/msg/ExecutiveState.idl (moth_msgs::msg::dds_::ExecutiveState_).

# stamp: wall-clock time of the transition; frame_id: empty.
std_msgs/Header header
# The state entered, as moth::rt::to_string(State) names it: "configured", "armed", "running",
# "stopping", "stopped" or "fault".
string state
# Why the executive faulted (the latched fault's text); empty when no fault happened.
string fault
