# Space HIL scenario regression tests (stepped mode). dtc: calibration and CoR; teleop: the rest.
moth_add_test(hil_space_calibration_test SOURCES calibration_scenario_test.cc LIBS moth_hil_catalog LABELS integration threaded)
moth_add_test(hil_space_cor_test SOURCES cor_scenario_test.cc LIBS moth_hil_catalog LABELS integration threaded)
moth_add_test(hil_space_config_test SOURCES space_config_test.cc LIBS moth_hil_catalog LABELS unit)
moth_add_test(hil_space_teleop_scenario_test SOURCES teleop_scenario_test.cc LIBS moth_hil_catalog LABELS integration threaded)
moth_add_test(hil_space_teleop_config_test SOURCES teleop_config_test.cc LIBS moth_hil_catalog LABELS unit)
moth_add_test(hil_space_operator_input_test SOURCES operator_input_test.cc LIBS moth_hil_catalog
              LABELS integration threaded)
# The rig boundary: the rig interface against a back-end double, and the back-end factory.
moth_add_test(hil_space_rig_interface_test SOURCES rig_interface_test.cc LIBS moth_hil_space LABELS unit)
moth_add_test(hil_space_rig_backend_factory_test SOURCES rig_backend_factory_test.cc LIBS moth_hil_catalog
              LABELS integration threaded)
# The frame-based simulated back-end against plant/rig stepped directly.
moth_add_test(hil_space_frame_rig_backend_test SOURCES frame_rig_backend_test.cc LIBS moth_hil_space LABELS unit)
# Which rig a table delay belongs to: recorded by the calibration, checked by its readers.
moth_add_test(hil_space_rig_identity_test SOURCES rig_identity_test.cc LIBS moth_hil_catalog
              LABELS integration threaded)
# CAN faults injected into the emulated rig (hils1, 3 s each): detection, naming, safe stop.
moth_add_test(hil_space_can_fault_test SOURCES can_fault_test.cc LIBS moth_hil_catalog
              LABELS integration threaded)
