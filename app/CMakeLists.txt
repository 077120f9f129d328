# app/ targets: the scenario-file reader (rubsim_app_lib, with the rotor section and the modal
# analysis of `rubsim modal`) and the `rubsim` command-line program.
add_library(rubsim_app_lib scenario.cpp rotor_scenario.cpp modal_command.cpp)
target_link_libraries(rubsim_app_lib PUBLIC rubsim_engine rubsim_rotor rubsim_rotor_element
                      PRIVATE yaml-cpp rubsim_flags)

add_executable(rubsim main.cpp)
target_link_libraries(rubsim PRIVATE rubsim_app_lib CLI11::CLI11 rubsim_flags)
target_compile_definitions(rubsim PRIVATE RUBSIM_VERSION="${PROJECT_VERSION}")
