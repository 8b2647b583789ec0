#!/bin/sh
# CAN faults over real SocketCAN: `moth devsim` (the emulated rig on vcan0..vcan4) and
# `moth run --can ... --clock stepped` as two processes, hils1 cut to 10 s with the pull starting
# at 0.2 s. One case per call:
#   bus_off         devsim sends a CAN_ERR_BUSOFF error frame on hexa-a (vcan1) at 0.6 s
#   heartbeat_loss  the drive of hexa_table.arm3 stops its heartbeat at 0.4 s
#   devsim_killed   devsim is killed (SIGKILL) once the run is under way
#   emcy, missing_tpdo, ft_pair_mismatch, drive_fault
#                   injected by devsim at 0.6 s (xy_table.y, hexa_table.arm5, the F/T sensor,
#                   hexa_table.arm2), as the in-process tests inject them
# Each must end with moth run's exit code 1 (a fault), the fault named in summary.json, and the
# run stopped (the tables and the arm at rest in the last rows of log.csv).
#   can_faults_vcan.sh MOTH_EXE SOURCE_DIR CASE
set -eu
moth=$1
src=$2
case=$3
out=$(mktemp -d /tmp/moth-canfault.XXXXXX)
devsim_pid=
run_pid=
cleanup() {
  [ -n "$devsim_pid" ] && kill "$devsim_pid" 2>/dev/null || true
  [ -n "$run_pid" ] && kill "$run_pid" 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT
. "$(dirname "$0")/vcan_test_lib.sh"
require_vcan
# The rig copy for a slow guest (vcan_test_lib.sh) and a 5 s answer timeout. The run is long
# enough (10 s of cycles, 100 s and more of wall time in a QEMU guest) that each injected fault
# is detected well before its end; the fault ends it.
write_slow_guest_rig
sed -e "s#\.\./#$src/config/#g" -e 's/^duration_s: 30/duration_s: 10/' \
    -e 's/- \[1.0, 0.0\]/- [0.2, 0.0]/' -e 's/- \[1.0, 1.4\]/- [0.2, 1.4]/' \
    -e "s#^rig: .*#rig: {file: $out/space-rig.yaml, answer_timeout_s: 5}#" \
    "$src/config/scenarios/hils1.yaml" > "$out/scenario.yaml"
grep -q "^rig: {file: $out/space-rig.yaml" "$out/scenario.yaml" || { echo "no rig: line in hils1.yaml" >&2; exit 1; }
grep -q '^duration_s: 10$' "$out/scenario.yaml" || { echo "no duration_s: 30 in hils1.yaml" >&2; exit 1; }
inject=
case "$case" in
  bus_off) inject="--inject bus_off@0.6:hexa-a"; kind=can_bus_off ;;
  heartbeat_loss) inject="--inject heartbeat_loss@0.4:hexa_table.arm3"; kind=can_heartbeat_lost ;;
  devsim_killed) kind=can_no_answer ;;
  emcy) inject="--inject emcy@0.6:xy_table.y"; kind=can_emcy ;;
  missing_tpdo) inject="--inject missing_tpdo@0.6:hexa_table.arm5"; kind=can_missing_tpdo ;;
  ft_pair_mismatch) inject="--inject ft_pair_mismatch@0.6"; kind=ft_pair_mismatch ;;
  drive_fault) inject="--inject drive_fault@0.6:hexa_table.arm2"; kind=drive_fault ;;
  *) echo "unknown case $case" >&2; exit 2 ;;
esac
# The guest reads the binary over 9p: page it in first, so that no run stalls on it mid-cycle.
cat "$moth" > /dev/null
start=$(date +%s.%N)
# shellcheck disable=SC2086
start_devsim $inject
"$moth" run "$out/scenario.yaml" --clock stepped --no-dds -q --can $ifs --out "$out/run" \
  > "$out/run.out" 2>&1 &
run_pid=$!
if [ "$case" = devsim_killed ]; then
  # Under way (log.csv is there once the run has configured), then a few seconds of cycles:
  # the stepped two-process run does ~100 cycles per second in the QEMU guest.
  while kill -0 "$run_pid" 2>/dev/null && [ ! -s "$out/run/log.csv" ]; do sleep 0.2; done
  sleep 4
  kill -9 "$devsim_pid"
  wait "$devsim_pid" 2>/dev/null || true
  devsim_pid=
fi
rc=0
wait "$run_pid" || rc=$?
run_pid=
[ -n "$devsim_pid" ] && { kill "$devsim_pid"; wait "$devsim_pid" || true; devsim_pid=; }
end=$(date +%s.%N)
cat "$out/devsim.err" >&2
cat "$out/run.out" >&2
[ "$rc" -eq 1 ] || { echo "moth run: exit code $rc, expected 1 (a fault)" >&2; exit 1; }
/usr/bin/python3 - "$out/run" "$kind" "$case" <<'PY'
import csv, json, sys
run, kind, case = sys.argv[1:]
summary = json.load(open(run + "/summary.json"))
fault = summary["fault"]
print("fault:", json.dumps(fault))
assert summary["state"] == "fault", summary["state"]
assert fault and fault["kind"] == kind, fault
# Where the text names a bus, the record names the same one.
if " bus " in fault["text"]:
    assert " bus " + fault["bus"] + " " in fault["text"] or fault["text"].endswith(" bus " + fault["bus"]) or (" bus " + fault["bus"] + ":") in fault["text"], fault
if case == "bus_off":
    assert fault["bus"] == "hexa-a", fault
    # injected at run step 600 of devsim; the host's cycle 0 is a few SYNCs after devsim's
    # run step 0 (4 in-process): detected at 600 - 4 + 1 in lock-step.
    assert 596 <= fault["detected_cycle"] <= 600, fault
# Injected at devsim's step 600, 3-4 SYNCs ahead of the host's cycle 0: within 3 cycles of it.
injected_at_600 = {"bus_off", "emcy", "missing_tpdo", "ft_pair_mismatch", "drive_fault"}
if case in injected_at_600:
    assert 596 <= fault["detected_cycle"] <= 603, fault
if case == "emcy":
    assert fault["device"] == "xy_table.y" and fault["bus"] == "xy", fault
if case == "missing_tpdo":
    assert fault["node"] == 5 and fault["bus"] == "hexa-c", fault
if case == "ft_pair_mismatch":
    assert fault["bus"] == "slave", fault
if case == "drive_fault":
    assert fault["node"] == 2 and fault["bus"] == "hexa-a", fault
    assert "statusword" in fault["text"], fault
if case == "heartbeat_loss":
    assert fault["node"] == 3 and fault["bus"] == "hexa-b", fault
    assert fault["detected_cycle"] > 400, fault
rows = list(csv.DictReader(open(run + "/log.csv")))
detected = int(fault["detected_cycle"])
assert len(rows) > detected, (len(rows), detected)
if case == "devsim_killed":
    # Nothing answers any more: every part is off, the stop ends at once, and nothing more is
    # measured (the last measurement is held).
    after = rows[detected:]
    assert len(after) <= 3, len(after)
    assert all(r["table_x_m"] == after[0]["table_x_m"] for r in after), after
    print("rows %d, detected at cycle %d, %d rows after it" % (len(rows), detected, len(after)))
else:
    last, before = rows[-1], rows[-11]
    table_rate = abs(float(last["table_x_m"]) - float(before["table_x_m"])) / 0.010
    arm = abs(float(last["v_s_x_mps"]))
    print("rows %d, detected at cycle %d, table x rate at the end %.3g m/s, arm %.3g m/s"
          % (len(rows), detected, table_rate, arm))
    assert table_rate < 1e-4, table_rate
    assert arm < 1e-4, arm
PY
echo "case $case: wall $(echo "$end - $start" | bc) s"
