# rubsim_elements: named builders for bodies, joints and force elements (on top of the engine),
# the electromagnetic actuator and the linkage of the active auxiliary bearing. The controller's
# bearing model (controller/bearing_model.h) is header-only: included, not linked, so that
# rubsim_controller may depend on rubsim_elements without a cycle.
add_library(rubsim_elements elements.cpp signal_force.cpp actuator.cpp active_bearing.cpp)
target_link_libraries(rubsim_elements PUBLIC rubsim_engine PRIVATE rubsim_flags)
