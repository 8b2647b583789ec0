moth_add_test(plant_devices_test SOURCES ft_sensor_device_test.cc slave_rig_exchange_test.cc
              LIBS moth_plant_devices moth_drivers_can LABELS unit)
