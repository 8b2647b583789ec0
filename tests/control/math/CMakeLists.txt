moth_add_test(control_math_pose6_test SOURCES pose6_test.cc LIBS moth_control_math LABELS unit)
