# rubsim_controller (rubsim::controller): discrete-time control laws on plain numbers (design
# section 7), below the engine: PID, actuator current control, the three-phase trajectory, the
# contact-force estimate, the synchronous filter, the controller's bearing model. The cascade
# controller element that samples them in a model is elements/cascade.h.
rubsim_add_library(rubsim_controller EXPORT controller HEADERS controller
  SOURCES
    pid.cpp
    actuator_control.cpp
    trajectory.cpp
    contact_force_estimate.cpp
    synchronous_filter.cpp)

# controller/tools/tracking_circle: the tracking runs of [T 2.6.1] (the Catch2 test's, through
# tests/controller/tracking.h) written to HDF5 for docs/validation.md; built with the tests,
# whose plant it runs.
if(RUBSIM_BUILD_TESTS)
  add_executable(tracking_circle tools/tracking_circle.cpp)
  target_include_directories(tracking_circle PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(tracking_circle PRIVATE rubsim_controller_test_plants CLI11::CLI11
                        rubsim_flags)
endif()
