moth_add_test(drivers_can_test
              SOURCES can_frame_test.cc in_process_bus_test.cc error_frame_test.cc bus_timing_test.cc
                      bus_load_test.cc
                      socketcan_host_test.cc
              LIBS moth_drivers_can LABELS unit)
# Needs real SocketCAN with vcan0..vcan3: tools/vcan-run -n 4 -- ctest -L vcan (tools/test).
# Registered unless -DMOTH_VCAN_TESTS=OFF (tests/CMakeLists.txt).
if(MOTH_VCAN_TESTS)
  set(_vcan_registration "")
else()
  set(_vcan_registration BUILD_ONLY)
endif()
moth_add_test(drivers_can_vcan_test SOURCES socketcan_vcan_test.cc LIBS moth_drivers_can
              LABELS vcan ${_vcan_registration})
