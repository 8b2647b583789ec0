moth_add_test(hil_scenario_test SOURCES scenario_test.cc LIBS moth_hil_catalog LABELS unit threaded)
