# rubsim_elements (rubsim::elements): named builders for bodies, joints, force elements and
# contact elements (set-valued and Hunt-Crossley) on top of the engine; the electromagnetic
# actuator, the linkage of the active auxiliary bearing and its cascade controller [T 2.3] (an
# engine Controller built from the control laws of controller/).
rubsim_add_library(rubsim_elements EXPORT elements HEADERS elements
  SOURCES
    elements.cpp
    signal_force.cpp
    actuator.cpp
    active_bearing.cpp
    contact_elements.cpp
    regularised.cpp
    cascade.cpp
    pid_controller.cpp
  PUBLIC rubsim_engine rubsim_controller)
