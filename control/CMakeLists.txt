# control: 6-vector and pose math, payload model, teleoperation laws, delay line, delay-time
# compensation, rbd, qp, humanoid QP. plant may link control/math and control/rbd only (the layer
# rules: tests/layering/layer_rules.h).
# Subsystems: moth_subsystem(control <sub> DEPS ...), one line each.
moth_subsystem(control math DEPS Eigen3::Eigen)
moth_subsystem(control qp DEPS moth_rt_core Eigen3::Eigen)
moth_subsystem(control payload DEPS moth_rt_core Eigen3::Eigen moth_control_math)
moth_subsystem(control dtc DEPS moth_control_math moth_control_payload)
moth_subsystem(control delay DEPS moth_rt_core Eigen3::Eigen)
moth_subsystem(control teleop DEPS moth_rt_core Eigen3::Eigen moth_control_math moth_control_payload)
moth_subsystem(control rbd DEPS moth_rt_core Eigen3::Eigen moth_control_math urdfdom::urdfdom_model)
moth_subsystem(control humanoid DEPS moth_rt_core Eigen3::Eigen moth_control_rbd moth_control_qp)
moth_layer(control)
