# plant: simulated physics (payload, rig, ODE humanoid world) and device emulators.
# Subsystems: moth_subsystem(plant <sub> DEPS ...), one line each. plant may use control's math
# and models (control/math, control/rbd), never its controllers (tests/layering checks it).
moth_subsystem(plant ode DEPS moth_rt_core moth_control_rbd Eigen3::Eigen PkgConfig::ODE
               urdfdom::urdfdom_model)
moth_subsystem(plant rig DEPS moth_rt_core Eigen3::Eigen moth_control_math)
# Emulated CAN devices (server side of the drivers' protocols) around plant/rig's models.
moth_subsystem(plant devices DEPS moth_plant_rig moth_drivers_ft moth_drivers_slave_arm
               moth_drivers_canopen moth_drivers_hexa
               moth_control_math Eigen3::Eigen)
moth_layer(plant)
