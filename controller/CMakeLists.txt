# rubsim_controller: discrete-time control laws sampled at their own period (design section 7).
add_library(rubsim_controller pid.cpp)
target_link_libraries(rubsim_controller PUBLIC Eigen3::Eigen PRIVATE rubsim_flags)
