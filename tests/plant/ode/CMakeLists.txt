moth_add_test(plant_ode_urdf_world_test
  SOURCES urdf_world_model_test.cc urdf_world_kinematics_test.cc urdf_world_dynamics_test.cc
          urdf_world_errors_test.cc urdf_world_alloc_test.cc
  LIBS moth_plant_ode
  LABELS unit)
moth_add_test(plant_ode_push_pull_test
  SOURCES push_pull_friction_test.cc push_pull_robot_test.cc push_pull_alloc_test.cc
  LIBS moth_plant_ode
  LABELS unit)
moth_add_test(plant_ode_push_pull_stepping_test
  SOURCES push_pull_stepping_test.cc
  LIBS moth_plant_ode
  LABELS slow TIMEOUT 300)
