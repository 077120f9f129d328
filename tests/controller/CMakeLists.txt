# tests of controller/: the kernels on plain numbers, and the cascade controller in closed loop
# with the engine on the plants of bearing_plant.h.
# The plants and the tracking runs of [T 2.6.1] (tracking.h): shared by test_controller and the
# tool controller/tools/tracking_circle.cpp (the runs of the test written to HDF5).
add_library(rubsim_controller_test_plants STATIC bearing_plant.cpp tracking.cpp)
target_link_libraries(rubsim_controller_test_plants PUBLIC rubsim_controller rubsim_elements PRIVATE rubsim_flags rubsim_source_root)
rubsim_add_test(test_controller
                SOURCES test_pid.cpp test_trajectory.cpp test_actuator_control.cpp
                        test_contact_force_estimate.cpp test_cascade.cpp
                        test_synchronous_filter.cpp
                LIBS rubsim_controller_test_plants rubsim_controller rubsim_h5)
target_sources(test_controller PRIVATE $<TARGET_OBJECTS:rubsim_malloc_counter>)
