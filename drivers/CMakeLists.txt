# drivers: CAN frames and transports, CANopen, device drivers and their geometry (the HEXA's
# kinematics); no dynamics. Subsystems: moth_subsystem(drivers <sub> DEPS ...), one line each.
moth_subsystem(drivers can DEPS moth_rt_core)
moth_subsystem(drivers hexa DEPS moth_rt_core Eigen3::Eigen)
moth_layer(drivers DEPS moth_rt)
