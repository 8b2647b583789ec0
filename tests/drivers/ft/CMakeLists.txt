moth_add_test(drivers_ft_test SOURCES ft_codec_test.cc ft_driver_test.cc ft_device_protocol_test.cc
              LIBS moth_drivers_ft LABELS unit)
