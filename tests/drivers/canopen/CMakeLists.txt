moth_add_test(drivers_canopen_test
              SOURCES pdo_test.cc nmt_sync_test.cc sdo_test.cc heartbeat_emcy_test.cc
                      cia402_test.cc device_node_test.cc
              LIBS moth_drivers_canopen LABELS unit)
