moth_add_test(drivers_hexa_table_test SOURCES hexa_table_test.cc LIBS moth_drivers_hexa_table
              LABELS unit)
