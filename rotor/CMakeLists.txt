# rubsim_rotor: finite-element shaft (beam element kernel, shaft/disk/bearing assembly), modal
# analysis, Campbell diagram, modal reduction, the two test-rig rotors of [T]. Plain sparse
# matrices out; knows nothing of the engine's Model or Data.
add_library(rubsim_rotor
  beam_element.cpp
  shaft.cpp
  modal.cpp
  rigs.cpp
)
target_link_libraries(rubsim_rotor PUBLIC Eigen3::Eigen PRIVATE rubsim_flags)
