# plant/rig tests: one line per test program (table servo: dtc; slave arm, F/T: teleop).
moth_add_test(plant_rig_table_servo_test SOURCES table_servo_test.cc LIBS moth_plant_rig LABELS unit)
moth_add_test(plant_rig_slave_arm_test SOURCES slave_arm_test.cc LIBS moth_plant_rig LABELS unit)
moth_add_test(plant_rig_ft_sensor_test SOURCES ft_sensor_test.cc LIBS moth_plant_rig LABELS unit)
moth_add_test(plant_rig_slave_rig_test SOURCES slave_rig_test.cc LIBS moth_plant_rig LABELS unit)
