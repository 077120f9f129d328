# rubsim_rotor (rubsim::rotor): the rotor model layer on top of the engine, the elements and the
# rotor kernels (rotor/CMakeLists.txt).
rubsim_add_library(rubsim_rotor EXPORT rotor HEADERS rotor/model
  SOURCES
    rotor_element.cpp
    rotor_model.cpp
    rig_models.cpp
    rub_scenarios.cpp
    rub_observer.cpp
    drive.cpp
    controlled_scenarios.cpp
  PUBLIC rubsim_rotor_kernels rubsim_engine rubsim_elements rubsim_controller)
