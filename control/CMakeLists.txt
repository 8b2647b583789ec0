# control: teleoperation laws, delay line, delay-time compensation, rbd, qp, humanoid QP.
# Subsystems: moth_subsystem(control <sub> DEPS ...), one line each.
moth_layer(control DEPS moth_drivers)
