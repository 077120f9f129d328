# rubsim_rotor_kernels (rubsim::rotor_kernels): finite-element shaft (beam element kernel,
# shaft/disk/bearing assembly), modal analysis, Campbell diagram, modal and Craig-Bampton
# reduction, the two test-rig rotors of [T], rub-state classification. Plain sparse matrices
# and arrays out; knows nothing of the engine's Model or Data.
rubsim_add_library(rubsim_rotor_kernels EXPORT rotor_kernels HEADERS rotor
  SOURCES
    beam_element.cpp
    shaft.cpp
    modal.cpp
    linear_rotor.cpp
    rigs.cpp
    rub_state.cpp)

# rubsim_rotor (rubsim::rotor), rotor/model/: the rotor as an engine element (spinning linear
# body, node frames, spin-locked unbalance and loads), the drive, the public rotor-model builder
# (rotor/model/rotor_model.h) and the rig presets of [T] built on it.
add_subdirectory(model)

# rig_frequency_fit: the calibration of the rig rotors on the measured frequencies [T Tables 3.1,
# 3.2] (docs/rig-parameters.md "Frequency calibration"); a program, not part of the libraries.
add_executable(rig_frequency_fit tools/rig_frequency_fit.cpp)
target_link_libraries(rig_frequency_fit PRIVATE rubsim_rotor_kernels rubsim_flags)
