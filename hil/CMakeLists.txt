# hil: configuration mapping and scenarios; wires control, plant, drivers and publication.
# Subsystems: moth_subsystem(hil <sub> DEPS ...), one line each.
moth_layer(hil DEPS moth_control moth_plant)
