# C++ example programs (the YAML scenarios beside them are run by the `rubsim` program).
add_executable(example_rotor_rub rotor_rub.cpp)
target_link_libraries(example_rotor_rub PRIVATE rubsim_rotor_element rubsim_flags)
add_executable(example_rub_scenarios rub_scenarios.cpp)
target_link_libraries(example_rub_scenarios PRIVATE rubsim_rotor_element rubsim_flags)
