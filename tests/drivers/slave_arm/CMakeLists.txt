moth_add_test(drivers_slave_arm_test SOURCES arm_profile_test.cc arm_driver_test.cc
              LIBS moth_drivers_slave_arm LABELS unit)
