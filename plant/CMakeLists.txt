# plant: simulated physics (payload, rig, ODE humanoid world) and device emulators.
# Subsystems: moth_subsystem(plant <sub> DEPS ...), one line each.
moth_subsystem(plant ode DEPS moth_rt_core moth_control_rbd Eigen3::Eigen PkgConfig::ODE urdfdom::urdfdom_model)
moth_subsystem(plant rig DEPS moth_rt_core Eigen3::Eigen)
moth_layer(plant DEPS moth_drivers)
