moth_add_test(tools_operator_keys_test SOURCES keys_test.cc LIBS moth_tools_operator LABELS unit)
# tmux runs `moth operator`; DDS participants start Cyclone's threads.
moth_add_test(tools_operator_tmux_test SOURCES operator_tmux_test.cc LIBS moth_hil_dds
              LABELS integration threaded)
target_include_directories(tools_operator_tmux_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tools_operator_tmux_test PRIVATE MOTH_EXE="$<TARGET_FILE:moth>")
add_dependencies(tools_operator_tmux_test moth)
