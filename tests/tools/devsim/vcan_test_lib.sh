# What the two-process vcan tests share (sourced by *_vcan.sh; POSIX sh). Each script sets
# `moth`, `src` and `out` first, and `devsim_pid=` (its cleanup kills what start_devsim leaves).
# shellcheck shell=sh

ifs=vcan0,vcan1,vcan2,vcan3,vcan4

# The shipped rig's five buses must exist: tools/vcan-run -n 5 makes them in its guest.
require_vcan() {
  for i in 0 1 2 3 4; do
    ip link show vcan$i >/dev/null 2>&1 || { echo "no vcan$i: run inside tools/vcan-run -n 5" >&2; exit 1; }
  done
}

# $out/space-rig.yaml: the shipped rig with a heartbeat every 1 s instead of 100 ms. A guest's
# emulated CPU on a loaded machine can stall a process for 0.3 s and more: beyond the shipped
# heartbeat consumer's 2.5 periods (wall-clock time), which would take it for a fault before
# anything was injected. Scenarios pair it with `answer_timeout_s: 5` for the same reason.
write_slow_guest_rig() {
  sed 's/^heartbeat_period_ms: .*/heartbeat_period_ms: 1000/' "$src/config/rig/space-rig.yaml" \
    > "$out/space-rig.yaml"
  grep -q '^heartbeat_period_ms: 1000$' "$out/space-rig.yaml" ||
    { echo "no heartbeat_period_ms in space-rig.yaml" >&2; exit 1; }
}

# Starts `moth devsim` on the five buses with the rig copy and the shipped models, extra
# arguments appended (e.g. --inject ...), stderr to $out/devsim.err; sets devsim_pid and returns
# once it listens: moth run's configure sends what devsim must see (the F/T start command), and a
# guest on a loaded machine can take seconds to load the program.
start_devsim() {
  "$moth" devsim --rig "$out/space-rig.yaml" --tables "$src/config/rig/tables.yaml" \
    --slave-rig "$src/config/rig/slave-rig.yaml" --can $ifs "$@" 2> "$out/devsim.err" &
  devsim_pid=$!
  for _ in $(seq 600); do
    grep -q "waiting for SYNC" "$out/devsim.err" && return 0
    kill -0 "$devsim_pid" 2>/dev/null || { cat "$out/devsim.err" >&2; exit 1; }
    sleep 0.1
  done
  echo "moth devsim did not start in 60 s" >&2
  exit 1
}
