moth_add_test(rt_buffers_spsc_ring_test SOURCES spsc_ring_test.cc LIBS moth_rt_core LABELS unit threaded)
moth_add_test(rt_buffers_latest_value_test SOURCES latest_value_test.cc LIBS moth_rt_core
              LABELS unit threaded)
moth_add_test(rt_buffers_histogram_test SOURCES histogram_test.cc LIBS moth_rt_core LABELS unit threaded)
moth_add_test(rt_buffers_cycle_stats_test SOURCES cycle_stats_test.cc LIBS moth_rt_core
              LABELS unit threaded)
moth_add_test(rt_buffers_row_ring_test SOURCES row_ring_test.cc LIBS moth_rt_core
              LABELS unit threaded)
