moth_add_test(drivers_hexa_geometry_test SOURCES hexa_geometry_test.cc LIBS moth_drivers_hexa LABELS unit)
moth_add_test(drivers_hexa_kinematics_test SOURCES hexa_kinematics_test.cc LIBS moth_drivers_hexa
              LABELS unit)
