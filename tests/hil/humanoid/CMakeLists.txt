# The push/pull scenarios (kind push_pull) end to end in the executive.
moth_add_test(hil_humanoid_config_test SOURCES push_pull_config_test.cc LIBS moth_hil_catalog LABELS unit)
moth_add_test(hil_humanoid_wiring_test SOURCES push_pull_wiring_test.cc LIBS moth_hil_catalog LABELS unit)
moth_add_test(hil_humanoid_scenario_test SOURCES push_pull_scenario_test.cc LIBS moth_hil_catalog
              LABELS integration threaded slow TIMEOUT 120)
# The thesis' table (must-hold rows): not registered by default, the rows do not hold yet
# (hil/humanoid/README.md, "Status against the thesis").
option(MOTH_HUMANOID_THESIS_TESTS "Register the push/pull thesis acceptance test" OFF)
if(MOTH_HUMANOID_THESIS_TESTS)
  moth_add_test(hil_humanoid_thesis_test SOURCES push_pull_thesis_test.cc LIBS moth_hil_catalog
                LABELS slow threaded TIMEOUT 300)
endif()
# The two-robot files' plant on the hardware thread: short, threaded (TSan checks the hand-over).
moth_add_test(hil_humanoid_concurrent_plant_test SOURCES concurrent_plant_test.cc
              LIBS moth_hil_catalog LABELS integration threaded TIMEOUT 300)
# Whether a scenario can stand (moth statics), and the tipping model against the plant.
moth_add_test(hil_humanoid_statics_test SOURCES push_pull_statics_test.cc LIBS moth_hil_catalog
              LABELS integration TIMEOUT 120)
