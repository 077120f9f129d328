# tests of rotor/
rubsim_add_test(test_rotor_beam_element SOURCES test_beam_element.cpp LIBS rubsim_rotor_kernels)
rubsim_add_test(test_rotor_shaft SOURCES test_shaft.cpp LIBS rubsim_rotor_kernels)
rubsim_add_test(test_rotor_modal SOURCES test_modal.cpp test_modal_textbook.cpp test_friswell.cpp
                LIBS rubsim_rotor_kernels)
rubsim_add_test(test_rotor_rigs SOURCES test_rigs.cpp LIBS rubsim_rotor_kernels)
rubsim_add_test(test_rotor_linear SOURCES test_linear_rotor.cpp LIBS rubsim_rotor_kernels)
# The rotor as an engine element; test_rotor_alloc.cpp uses the allocation counter.
rubsim_add_test(test_rotor_element
  SOURCES test_rotor_element.cpp test_ring_rub.cpp test_craig_bampton_time.cpp test_rig_models.cpp
          test_rotor_gravity.cpp test_rotor_alloc.cpp $<TARGET_OBJECTS:rubsim_malloc_counter>
  LIBS rubsim_rotor)
# Rub-state classification: the kernel on synthetic orbits, and classified simulations.
rubsim_add_test(test_rotor_rub_state SOURCES test_rub_state.cpp test_rub_state_sim.cpp
                LIBS rubsim_rotor_kernels rubsim_elements rubsim_elements)
# The online rub-state classifier against the batch one on a scenario history; its flat heap.
rubsim_add_test(test_rotor_rub_state_online SOURCES test_rub_state_online.cpp
                LIBS rubsim_rotor)
# Uncontrolled rub scenarios of [T] (rotor/model/rub_scenarios.h), short CI variants.
rubsim_add_test(test_rotor_rub_scenarios SOURCES test_rub_scenarios.cpp test_rub_edges.cpp
                LIBS rubsim_rotor)
# The rub scenarios as scenario files (`rub_scenario`, app/rotor_scenario.h) and the rub state of a
# run in HDF5 (the rub-state observer, rotor/model/rub_observer.h).
rubsim_add_test(test_rotor_rub_yaml SOURCES test_rub_yaml.cpp LIBS rubsim_app_lib)
# The drive: motor inertia, torsional coupling, speed PID [T 2.68, 2.69].
rubsim_add_test(test_rotor_drive SOURCES test_drive.cpp LIBS rubsim_rotor)
# Controlled rub scenarios on the active auxiliary bearing (rotor/model/controlled_scenarios.h).
rubsim_add_test(test_rotor_controlled SOURCES test_controlled_scenarios.cpp LIBS rubsim_rotor)
# Energy bookkeeping of a rubbing rotor and the laws at every step.
rubsim_add_test(test_rotor_rub_energy SOURCES test_rub_energy.cpp LIBS rubsim_elements rubsim_elements)
# The public rotor-model builder (rotor/model/rotor_model.h) against the rig preset.
rubsim_add_test(test_rotor_model SOURCES test_rotor_model.cpp LIBS rubsim_rotor)
