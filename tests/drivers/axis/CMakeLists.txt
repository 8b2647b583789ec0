moth_add_test(drivers_axis_test SOURCES csp_axis_test.cc LIBS moth_drivers_axis LABELS unit)
# Needs real SocketCAN (vcan0): tools/vcan-run -- ctest -L vcan (tools/test).
if(MOTH_VCAN_TESTS)
  set(_vcan_registration "")
else()
  set(_vcan_registration BUILD_ONLY)
endif()
moth_add_test(drivers_axis_vcan_test SOURCES csp_axis_vcan_test.cc LIBS moth_drivers_axis
              LABELS vcan ${_vcan_registration})
