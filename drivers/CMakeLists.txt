# drivers: CAN frames and transports, CANopen, device drivers. Knows nothing of physics.
# Subsystems: moth_subsystem(drivers <sub> DEPS ...), one line each.
moth_subsystem(drivers can DEPS moth_rt_core)
moth_layer(drivers DEPS moth_rt)
