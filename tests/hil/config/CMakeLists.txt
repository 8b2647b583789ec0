moth_add_test(hil_config_reader_test SOURCES reader_test.cc LIBS moth_hil_config LABELS unit)
