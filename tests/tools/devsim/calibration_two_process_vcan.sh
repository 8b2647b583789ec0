#!/bin/sh
# table-delay-calibration (config/scenarios/table-delay-calibration.yaml) with its chirps
# shortened to 2 x 1 s (1 -> 8 Hz, settles of 0.1 s: 2.3 s) as two processes over real SocketCAN,
# `moth devsim` and `moth run --can vcan0,...,vcan4 --clock stepped`, against the in-process run:
# the delay the frames make must be identified the same on both. In stepped mode both are
# lock-step on the SYNC counter, so log.csv is bit-identical (the tables' rig logs no ground truth)
# and identified_delay_s and identified_hexa_delay_s in summary.json are equal; the test also
# checks them within 1e-9 s, and the X-Y and HEXA delays against the frames' 2 ms plus the servo
# models' lag (in-process ground truth, within 2 %: the short chirp's fit).
#   calibration_two_process_vcan.sh MOTH_EXE SOURCE_DIR
# MOTH_DEVSIM_TEST_KEEP=1 keeps the run's directory and prints its path.
set -eu
moth=$1
src=$(cd "$2" && pwd)
out=$(mktemp -d /tmp/moth-devsim-cal.XXXXXX)
devsim_pid=
cleanup() {
  [ -n "$devsim_pid" ] && kill "$devsim_pid" 2>/dev/null || true
  if [ "${MOTH_DEVSIM_TEST_KEEP:-0}" = 1 ]; then echo "kept $out" >&2; else rm -rf "$out"; fi
}
trap cleanup EXIT
. "$(dirname "$0")/vcan_test_lib.sh"
require_vcan

# The rig copy for a slow guest (vcan_test_lib.sh), with a 5 s answer timeout below.
write_slow_guest_rig
# The shipped scenario's excitation and fit, with shorter chirps; no write_delay_to (the shipped
# config/rig/table-delay.yaml stays as it is).
cat > "$out/calibration-vcan.yaml" <<EOF
name: table-delay-calibration-vcan
kind: table_calibration
description: the table-delay calibration with 2 x 1 s chirps (the two-process vcan test)
duration_s: 2.31
executive: {period_s: 0.001, clock: stepped, log_every_n_cycles: 1}
tables: {file: $src/config/rig/tables.yaml}
excitation: {amplitude_m: 0.002, f_start_hz: 1.0, f_end_hz: 8.0, sweep_s: 1, settle_s: 0.1}
measurement_noise_m: 1.0e-6
seed: 1
fit: {max_delay_ms: 60, denominator_order: 2, numerator_taps: 3}
rig: {file: $out/space-rig.yaml, answer_timeout_s: 5}
EOF

start_devsim
"$moth" run "$out/calibration-vcan.yaml" --no-dds -q --can $ifs --out "$out/vcan"
kill "$devsim_pid"
wait "$devsim_pid" || true
devsim_pid=
cat "$out/devsim.err" >&2
"$moth" run "$out/calibration-vcan.yaml" --no-dds -q --out "$out/inproc"

# "key": value of summary.json's metrics (one per line as moth writes it).
metric() {
  sed -n "s/^ *\"$1\": \([-0-9.eE+]*\),\{0,1\}$/\1/p" "$2"
}
status=0
for m in identified_delay_s identified_hexa_delay_s; do
  a=$(metric $m "$out/inproc/summary.json")
  b=$(metric $m "$out/vcan/summary.json")
  [ -n "$a" ] && [ -n "$b" ] || { echo "$m missing in summary.json" >&2; status=1; continue; }
  if awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; exit !(d <= 1e-9 && d >= -1e-9) }'; then
    echo "$m: in-process $a s, vcan $b s"
  else
    echo "$m: in-process $a s, vcan $b s: differ by more than 1e-9 s" >&2
    status=1
  fi
done
# The identified delays against the truth only the in-process run has.
for p in "" hexa_; do
  id=$(metric identified_${p}delay_s "$out/inproc/summary.json")
  truth=$(metric true_${p}delay_s "$out/inproc/summary.json")
  awk -v a="$id" -v t="$truth" 'BEGIN { e = (a - t) / t; exit !(e <= 0.02 && e >= -0.02) }' ||
    { echo "identified_${p}delay_s $id s is not within 2 % of the true $truth s" >&2; status=1; }
done
rows=$(($(wc -l < "$out/vcan/log.csv") - 1))
if [ "$rows" -lt 2300 ]; then
  echo "vcan log has only $rows rows" >&2
  status=1
elif cmp "$out/inproc/log.csv" "$out/vcan/log.csv"; then
  echo "log.csv bit-identical over $rows rows (in-process vs moth devsim on vcan)"
else
  diff "$out/inproc/log.csv" "$out/vcan/log.csv" | head -5 >&2
  status=1
fi
exit $status
