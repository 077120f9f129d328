# tests of controller/: the kernels on plain numbers, and the cascade controller in closed loop
# with the engine on the plants of bearing_plant.h.
rubsim_add_test(test_controller
                SOURCES test_pid.cpp test_trajectory.cpp test_actuator_control.cpp
                        test_contact_force_estimate.cpp test_cascade.cpp bearing_plant.cpp
                LIBS rubsim_controller rubsim_h5)
target_sources(test_controller PRIVATE $<TARGET_OBJECTS:rubsim_malloc_counter>)
