# hil: configuration mapping and scenarios; wires control, plant, drivers and publication.
# Subsystems: moth_subsystem(hil <sub> DEPS ...), one line each. The catalog (every scenario
# kind) comes last: it depends on all the builders.
moth_subsystem(hil config DEPS yaml-cpp moth_control moth_plant moth_drivers_rig moth_rt_core)
moth_subsystem(hil scenario DEPS moth_hil_config moth_rt_core)
moth_subsystem(hil demo DEPS moth_hil_scenario)
moth_subsystem(hil space DEPS moth_hil_config moth_hil_scenario moth_control moth_plant
               moth_drivers_xy_table moth_drivers_hexa_table moth_drivers_ft moth_drivers_slave_arm)
moth_subsystem(hil humanoid DEPS moth_hil_config moth_hil_scenario moth_control_humanoid
               moth_plant_ode)
moth_subsystem(hil dds DEPS CycloneDDS::ddsc moth_rt_core)
include(dds/idl.cmake)
moth_subsystem(hil catalog DEPS moth_hil_demo moth_hil_space moth_hil_humanoid)
moth_layer(hil DEPS moth_control moth_plant)
