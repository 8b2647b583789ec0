# control/rbd: every oracle runs on the hand-written shapes in urdf/ and on the humanoids in
# config/robots/ (skipped, with a message, when those are absent).
moth_add_test(control_rbd_urdf_loader_test SOURCES urdf_loader_test.cc
              LIBS moth_control_rbd LABELS unit)
moth_add_test(control_rbd_urdf_features_test SOURCES urdf_features_test.cc
              LIBS moth_control_rbd LABELS unit)
moth_add_test(control_rbd_kinematics_test SOURCES kinematics_test.cc
              LIBS moth_control_rbd LABELS unit)
moth_add_test(control_rbd_dynamics_test SOURCES dynamics_test.cc
              LIBS moth_control_rbd LABELS unit)
moth_add_test(control_rbd_free_floating_test SOURCES free_floating_test.cc
              LIBS moth_control_rbd LABELS unit)
moth_add_test(control_rbd_simulation_test SOURCES simulation_test.cc
              LIBS moth_control_rbd LABELS unit)
moth_add_test(control_rbd_alloc_test SOURCES alloc_test.cc
              LIBS moth_control_rbd moth_rt_core LABELS unit)
moth_add_test(control_rbd_robot_command_test
              SOURCES robot_command_test.cc ${PROJECT_SOURCE_DIR}/tools/cli/robot_command.cc
              LIBS moth_control_rbd CLI11::CLI11 LABELS unit)
target_include_directories(control_rbd_robot_command_test PRIVATE ${PROJECT_SOURCE_DIR})
# ODE as the independent oracle (plant/ode's UrdfWorld builds the same URDF as ODE bodies).
moth_add_test(control_rbd_ode_oracle_test SOURCES ode_oracle_test.cc
              LIBS moth_control_rbd moth_plant_ode LABELS integration)
