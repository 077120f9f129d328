# rubsim_controller: discrete-time control laws sampled at their own period (design section 7):
# the kernels on plain numbers and the cascade controller of [T 2.3] (a rubsim::Controller).
add_library(rubsim_controller pid.cpp actuator_control.cpp trajectory.cpp contact_force_estimate.cpp
            cascade.cpp)
target_link_libraries(rubsim_controller PUBLIC rubsim_engine Eigen3::Eigen PRIVATE rubsim_flags)
