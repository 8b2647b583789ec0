moth_add_test(tools_record_unit_test SOURCES ros2msg_test.cc LIBS moth_tools_record LABELS unit)
# Starts `moth record` and DDS participants (Cyclone's threads), and runs node (npm packages
# installed into the build tree on first use).
moth_add_test(tools_record_mcap_test SOURCES record_mcap_test.cc LIBS moth_hil_dds
              LABELS integration threaded)
target_compile_definitions(tools_record_mcap_test PRIVATE MOTH_EXE="$<TARGET_FILE:moth>")
add_dependencies(tools_record_mcap_test moth)
