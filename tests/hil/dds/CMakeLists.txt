moth_add_test(hil_dds_wire_test
              SOURCES msg_idl_test.cc topic_names_test.cc wire_types_test.cc
              LIBS moth_hil_dds LABELS unit)
# Creates DDS participants (Cyclone starts its receive, lease and discovery threads).
moth_add_test(hil_dds_loopback_test SOURCES loopback_test.cc LIBS moth_hil_dds
              LABELS integration threaded)
