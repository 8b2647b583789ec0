moth_add_test(tools_cli_test SOURCES cli_test.cc LIBS moth_rt_core LABELS integration threaded)
target_compile_definitions(tools_cli_test PRIVATE MOTH_EXE="$<TARGET_FILE:moth>")
add_dependencies(tools_cli_test moth)
