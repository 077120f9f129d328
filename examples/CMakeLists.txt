# C++ example programs (the YAML scenarios beside them are run by the `rubsim` program).
add_executable(example_rotor_rub rotor_rub.cpp)
target_link_libraries(example_rotor_rub PRIVATE rubsim_rotor_element rubsim_flags)
add_executable(example_rub_scenarios rub_scenarios.cpp)
target_link_libraries(example_rub_scenarios PRIVATE rubsim_rotor_element rubsim_flags)
# A user-written sampled controller (engine/control.h), run by CTest.
add_executable(example_custom_controller custom_controller.cpp)
target_link_libraries(example_custom_controller PRIVATE rubsim_controller rubsim_elements rubsim_flags)
if(RUBSIM_BUILD_TESTS)
  enable_testing()
  add_test(NAME example_custom_controller
           COMMAND example_custom_controller ${CMAKE_BINARY_DIR}/examples/custom_controller.h5)
  set_tests_properties(example_custom_controller PROPERTIES LABELS example TIMEOUT 120)
endif()
