# plant: simulated physics (payload, rig, ODE humanoid world) and device emulators.
# Subsystems: moth_subsystem(plant <sub> DEPS ...), one line each.
moth_layer(plant DEPS moth_drivers)
