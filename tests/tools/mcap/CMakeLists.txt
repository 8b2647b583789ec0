moth_add_test(tools_mcap_writer_test SOURCES writer_test.cc LIBS moth_tools_mcap LABELS unit)
