# drivers: CAN frames and transports, CANopen, device drivers. Knows nothing of physics.
# Subsystems: moth_subsystem(drivers <sub> DEPS ...), one line each.
moth_subsystem(drivers hexa DEPS moth_rt_core Eigen3::Eigen)
moth_layer(drivers DEPS moth_rt)
