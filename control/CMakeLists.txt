# Outer PID loop, subspace predictive control and its QP solver; knows nothing of aircraft.
b747_library(b747_control control)
target_link_libraries(b747_control PUBLIC Eigen3::Eigen)
