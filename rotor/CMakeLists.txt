# rubsim_rotor: finite-element shaft (beam element kernel, shaft/disk/bearing assembly), modal
# analysis, Campbell diagram, modal and Craig-Bampton reduction, the two test-rig rotors of [T].
# Plain sparse matrices out; knows nothing of the engine's Model or Data.
add_library(rubsim_rotor
  beam_element.cpp
  shaft.cpp
  modal.cpp
  linear_rotor.cpp
  rigs.cpp
  rub_state.cpp
)
target_link_libraries(rubsim_rotor PUBLIC Eigen3::Eigen PRIVATE rubsim_flags)

# rubsim_rotor_element: the rotor as an engine element (spinning linear body, node frames,
# spin-locked unbalance and loads) and the rig scenarios with the auxiliary-bearing ring.
add_library(rubsim_rotor_element
  rotor_element.cpp
  rig_models.cpp
  rub_scenarios.cpp
  rub_observer.cpp
  drive.cpp
  controlled_scenarios.cpp
)
target_link_libraries(rubsim_rotor_element PUBLIC rubsim_rotor rubsim_engine rubsim_contacts
                      rubsim_elements rubsim_controller PRIVATE rubsim_flags)

# rig_frequency_fit: the calibration of the rig rotors on the measured frequencies [T Tables 3.1,
# 3.2] (docs/rig-parameters.md "Frequency calibration"); a program, not part of the libraries.
add_executable(rig_frequency_fit tools/rig_frequency_fit.cpp)
target_link_libraries(rig_frequency_fit PRIVATE rubsim_rotor rubsim_flags)
