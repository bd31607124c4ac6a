# The plant: 6-DOF Boeing 747, actuators, engines, turbulence, sensors, faults, trim, linearize.
b747_library(b747_aircraft aircraft)
target_link_libraries(b747_aircraft PUBLIC Eigen3::Eigen)
