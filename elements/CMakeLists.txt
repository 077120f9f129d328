# rubsim_elements: named builders for bodies, joints and force elements (on top of the engine).
add_library(rubsim_elements elements.cpp signal_force.cpp)
target_link_libraries(rubsim_elements PUBLIC rubsim_engine PRIVATE rubsim_flags)
