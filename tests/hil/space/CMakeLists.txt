# Space HIL scenario regression tests (stepped mode). dtc: calibration and CoR; teleop: the rest.
moth_add_test(hil_space_calibration_test SOURCES calibration_scenario_test.cc LIBS moth_hil_catalog LABELS integration threaded)
moth_add_test(hil_space_cor_test SOURCES cor_scenario_test.cc LIBS moth_hil_catalog LABELS integration threaded)
moth_add_test(hil_space_config_test SOURCES space_config_test.cc LIBS moth_hil_catalog LABELS unit)
moth_add_test(hil_space_teleop_scenario_test SOURCES teleop_scenario_test.cc LIBS moth_hil_catalog LABELS integration threaded)
moth_add_test(hil_space_teleop_config_test SOURCES teleop_config_test.cc LIBS moth_hil_catalog LABELS unit)
moth_add_test(hil_space_operator_input_test SOURCES operator_input_test.cc LIBS moth_hil_catalog
              LABELS integration threaded)
