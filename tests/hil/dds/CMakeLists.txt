moth_add_test(hil_dds_wire_test
              SOURCES msg_idl_test.cc topic_names_test.cc wire_types_test.cc
                      publication_config_test.cc
              LIBS moth_hil_dds LABELS unit)
# Creates DDS participants (Cyclone starts its receive, lease and discovery threads).
moth_add_test(hil_dds_loopback_test SOURCES loopback_test.cc LIBS moth_hil_dds
              LABELS integration threaded)
# Runs the executive with the publisher and the operator subscriber in this process, the
# operator's writer on another participant.
moth_add_test(hil_dds_operator_test SOURCES operator_input_test.cc LIBS moth_hil_dds moth_hil_catalog
              LABELS integration threaded)
# `moth run` / `moth mon` as child processes, this test the separate subscriber or operator.
moth_add_test(hil_dds_process_test SOURCES process_test.cc LIBS moth_hil_dds moth_hil_catalog
              LABELS integration threaded)
target_compile_definitions(hil_dds_process_test PRIVATE MOTH_EXE="$<TARGET_FILE:moth>")
add_dependencies(hil_dds_process_test moth)
