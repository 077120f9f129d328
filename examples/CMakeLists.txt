# C++ example programs (the YAML scenarios beside them are run by the `rubsim` program).
add_executable(example_rotor_rub rotor_rub.cpp)
target_link_libraries(example_rotor_rub PRIVATE rubsim_rotor_element rubsim_flags)
