# control/humanoid: the motion generators on the rbd models of config/robots (no ODE).
moth_add_test(control_humanoid_joint_limits_test SOURCES joint_limits_test.cc
              LIBS moth_control_humanoid LABELS unit)
moth_add_test(control_humanoid_generator_test SOURCES generator_test.cc
              LIBS moth_control_humanoid LABELS unit)
moth_add_test(control_humanoid_alloc_test SOURCES alloc_test.cc
              LIBS moth_control_humanoid moth_rt_core LABELS unit)
moth_add_test(control_humanoid_dump_test SOURCES dump_test.cc
              LIBS moth_control_humanoid LABELS unit)
moth_add_test(control_humanoid_feasibility_test SOURCES feasibility_test.cc
              LIBS moth_control_humanoid LABELS unit)
moth_add_test(control_humanoid_sole_support_test SOURCES sole_support_test.cc
              LIBS moth_control_humanoid LABELS unit)
