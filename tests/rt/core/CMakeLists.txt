moth_add_test(rt_alloc_guard_test SOURCES alloc_guard_test.cc LIBS moth_rt_core LABELS unit threaded)
moth_add_test(rt_state_machine_test SOURCES state_machine_test.cc LIBS moth_rt_core LABELS unit)
moth_add_test(rt_cycle_clock_test SOURCES cycle_clock_test.cc LIBS moth_rt_core LABELS unit)
moth_add_test(rt_executive_test SOURCES executive_test.cc LIBS moth_rt_core LABELS unit threaded)
moth_add_test(rt_row_fanout_test SOURCES row_fanout_test.cc LIBS moth_rt_core
              LABELS unit threaded)
moth_add_test(rt_input_registry_test SOURCES input_registry_test.cc LIBS moth_rt_core
              LABELS unit threaded)
moth_add_test(rt_concurrent_hardware_test SOURCES concurrent_hardware_test.cc LIBS moth_rt_core LABELS unit threaded)
