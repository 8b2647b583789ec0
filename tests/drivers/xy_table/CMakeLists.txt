moth_add_test(drivers_xy_table_test SOURCES xy_table_test.cc LIBS moth_drivers_xy_table
              LABELS unit)
