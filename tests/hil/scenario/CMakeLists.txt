moth_add_test(hil_scenario_test SOURCES scenario_test.cc LIBS moth_hil_catalog LABELS unit threaded)
# Two humanoids in ODE beside the space HIL chain: integration only (TSan's threaded job already
# runs the executive and the push/pull scenario on their own).
moth_add_test(hil_combined_scenario_test SOURCES combined_scenario_test.cc LIBS moth_hil_catalog
              LABELS integration TIMEOUT 300)
