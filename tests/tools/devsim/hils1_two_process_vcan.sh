#!/bin/sh
# hils1, shortened to 1 s with the operator's push moved to 0.1 s so that the payload and the arm
# move, as two processes over real SocketCAN: `moth devsim` (the emulated rig on vcan0..vcan4) and
# `moth run --can vcan0,...,vcan4 --clock stepped`, against the in-process run of the same
# scenario. Two checks:
#   1. log.csv bit-identical to the in-process one, except the column only the simulated back-end
#      has (f_s_true_x_N, the simulator's ground truth, which a CAN back-end cannot know): in
#      stepped mode both are lock-step on the SYNC counter;
#   2. `candump -L` on every interface during the run, decoded by devsim_candump_check into frames
#      per id per cycle against the rig file's layout (tests/tools/devsim/candump_capture.h).
#   hils1_two_process_vcan.sh MOTH_EXE CANDUMP_CHECK_EXE SOURCE_DIR
# MOTH_DEVSIM_TEST_KEEP=1 keeps the run's directory (logs, captures) and prints its path.
set -eu
moth=$1
check=$2
src=$(cd "$3" && pwd)
out=$(mktemp -d /tmp/moth-devsim-test.XXXXXX)
devsim_pid=
dump_pids=
cleanup() {
  [ -n "$devsim_pid" ] && kill "$devsim_pid" 2>/dev/null || true
  for p in $dump_pids; do kill "$p" 2>/dev/null || true; done
  if [ "${MOTH_DEVSIM_TEST_KEEP:-0}" = 1 ]; then echo "kept $out" >&2; else rm -rf "$out"; fi
}
trap cleanup EXIT
. "$(dirname "$0")/vcan_test_lib.sh"
require_vcan
command -v candump >/dev/null || { echo "candump missing: run tools/setup (can-utils)" >&2; exit 1; }

# The rig copy for a slow guest (vcan_test_lib.sh), and hils1's models and gains
# (config/scenarios/hils1.yaml) for 1 s with the push from 0.1 s. Lock-step makes the result
# independent of how long the waits are.
write_slow_guest_rig
cat > "$out/hils1-vcan.yaml" <<EOF
name: hils1-vcan
kind: space_hil
description: hils1 for 1 s with the push at 0.1 s (the two-process vcan test)
duration_s: 1
executive: {period_s: 0.001, clock: stepped}
payload: {file: $src/config/payloads/payload-4500kg.yaml}
tables: {file: $src/config/rig/tables.yaml}
compensation: {mode: predict, delay_from: $src/config/rig/table-delay.yaml}
slave_rig: {file: $src/config/rig/slave-rig.yaml}
teleop: {file: $src/config/teleop/thesis-table-2.2.yaml, force_feedback: true, delay_s: 0}
operator:
  master_force_N: [[0.0, 0.0], [0.1, 0.0], [0.1, 1.4], [1.0, 1.4]]
rig: {file: $out/space-rig.yaml, answer_timeout_s: 5}
EOF

mkdir "$out/capture"
for i in 0 1 2 3 4; do
  candump -L -d -r 4194304 vcan$i > "$out/capture/vcan$i.log" &
  dump_pids="$dump_pids $!"
done
# Each candump has its socket before the first frame goes out.
for p in $dump_pids; do
  for _ in $(seq 300); do
    ls -l /proc/$p/fd 2>/dev/null | grep -q 'socket:' && break
    sleep 0.1
  done
done
start_devsim
"$moth" run "$out/hils1-vcan.yaml" --no-dds -q --can $ifs --out "$out/vcan"
# devsim answers the run's last SYNC after moth run has ended, and candump reads what is queued
# only while it runs: a moment for both before they are stopped.
sleep 1
kill "$devsim_pid"
wait "$devsim_pid" || true
devsim_pid=
sleep 1
for p in $dump_pids; do kill -TERM "$p"; wait "$p" || true; done
dump_pids=
cat "$out/devsim.err" >&2
"$moth" run "$out/hils1-vcan.yaml" --no-dds -q --out "$out/inproc"

status=0
# 1. Drop the ground-truth column from the in-process log, then compare byte for byte.
col=$(head -1 "$out/inproc/log.csv" | tr ',' '\n' | grep -n '^f_s_true_x_N$' | cut -d: -f1)
[ -n "$col" ] || { echo "in-process log has no f_s_true_x_N column" >&2; exit 1; }
cut -d, -f"$col" --complement "$out/inproc/log.csv" > "$out/inproc.csv"
rows=$(($(wc -l < "$out/vcan/log.csv") - 1))
if [ "$rows" -lt 1400 ]; then
  echo "vcan log has only $rows rows (expected 1 s + the 0.5 s safe stop at 1 kHz)" >&2
  status=1
elif cmp "$out/inproc.csv" "$out/vcan/log.csv"; then
  echo "log.csv bit-identical over $rows rows (in-process vs moth devsim on vcan)"
else
  diff "$out/inproc.csv" "$out/vcan/log.csv" | head -5 >&2
  status=1
fi
# 2. The capture: one back-end cycle (one SYNC per bus) per log row.
"$check" "$out/space-rig.yaml" "$rows" \
  "$out"/capture/vcan0.log "$out"/capture/vcan1.log "$out"/capture/vcan2.log \
  "$out"/capture/vcan3.log "$out"/capture/vcan4.log || status=1
exit $status
