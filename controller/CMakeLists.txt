# rubsim_controller: discrete-time control laws sampled at their own period (design section 7):
# the kernels on plain numbers and the cascade controller of [T 2.3] (a rubsim::Controller).
add_library(rubsim_controller pid.cpp actuator_control.cpp trajectory.cpp contact_force_estimate.cpp
            synchronous_filter.cpp cascade.cpp)
target_link_libraries(rubsim_controller PUBLIC rubsim_engine Eigen3::Eigen PRIVATE rubsim_flags)

# controller/tools/tracking_circle: the tracking runs of [T 2.6.1] (the Catch2 test's, through
# tests/controller/tracking.h) written to HDF5 for docs/validation.md; built with the tests,
# whose plant it runs.
if(RUBSIM_BUILD_TESTS)
  add_executable(tracking_circle tools/tracking_circle.cpp)
  target_link_libraries(tracking_circle PRIVATE rubsim_controller_test_plants CLI11::CLI11
                        rubsim_flags)
endif()
