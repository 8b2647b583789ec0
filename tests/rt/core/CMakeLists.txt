moth_add_test(rt_alloc_guard_test SOURCES alloc_guard_test.cc LIBS moth_rt_core LABELS unit)
