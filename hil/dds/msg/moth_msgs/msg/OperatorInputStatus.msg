# What became of the operator's wrench samples (/moth/operator/wrench) since the run began.
# Published on /moth/operator/status (RELIABLE, TRANSIENT_LOCAL) whenever a count changes,
# at most 10 times a second. header.stamp: the executive's cycle time when it was sent.
std_msgs/Header header
uint64 received                 # samples taken from the topic
uint64 accepted                 # passed to the cycle as f_m
uint64 rejected_not_finite      # a NaN or infinite component
uint64 rejected_out_of_bounds   # |force| or |torque| above the configured bound
uint64 rejected_not_armed       # arrived while the executive was neither armed nor running
uint64 stale_timeouts           # times no sample came for the timeout, so f_m was set to zero
bool stale                      # f_m is zero now because the input went stale
string last_rejection           # why the last rejected sample was rejected ("" if none)
