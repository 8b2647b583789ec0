# The space HIL chain and the two-robot push/pull in one executive: HILS 2 (thesis §2.5.4-2.5.5,
# teleoperation with a 5 s delay, the rig behind its device frames) and the two humanoids moving
# the 200 kg box by QP (§4.3), every task of both at 1 kHz in one cycle. What it shows is the
# cost of the whole cycle: `moth bench cycle config/scenarios/space-hil-and-push-pull.yaml`
# prints every task's step time and the cycle without the ODE plant (the hardware stand-in).
# Each part runs as it would alone (the parts share nothing but the cycle), so its metrics are
# those of its own file over the same duration.
#   moth run config/scenarios/space-hil-and-push-pull.yaml --clock stepped --out /tmp/combined
name: space-hil-and-push-pull
kind: combined
description: HILS 2 and the two-robot QP push/pull of a 200 kg box in one executive (thesis 2.5, 4.3)
duration_s: 5
executive:
  period_s: 0.001
  clock: stepped
  safe_stop_timeout_s: 2
  concurrent_hardware: true  # as push-pull-2robots-qp.yaml (the ODE plant beside the cycle)
parts:
  - hils2.yaml
  - push-pull-2robots-qp.yaml
