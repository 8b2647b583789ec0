# drivers: CAN frames and transports, CANopen, device drivers and their geometry (the HEXA's
# kinematics); no dynamics. Subsystems: moth_subsystem(drivers <sub> DEPS ...), one line each.
moth_subsystem(drivers can DEPS moth_rt_core)
moth_subsystem(drivers hexa DEPS moth_rt_core Eigen3::Eigen)
moth_subsystem(drivers ft DEPS moth_rt_core moth_drivers_can)
moth_subsystem(drivers slave_arm DEPS moth_rt_core moth_drivers_can)
moth_subsystem(drivers rig DEPS moth_drivers_can moth_drivers_slave_arm moth_drivers_ft moth_drivers_hexa)
moth_subsystem(drivers canopen DEPS moth_drivers_can moth_rt_core)
moth_subsystem(drivers axis DEPS moth_drivers_canopen)
moth_subsystem(drivers xy_table DEPS moth_drivers_axis)
moth_subsystem(drivers hexa_table DEPS moth_drivers_axis moth_drivers_hexa)
moth_layer(drivers DEPS moth_rt)
