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

# Parameter studies (examples/studies, docs/sweeps.md), in CI: the short sweep over the
# disk-in-ring scenario (4 cases, -j 2; its summary feeds the regime-map plot test in tests/app),
# the controlled rig's robustness map (9 cases) and the Jeffcott run-up / run-down with its analysis. Started from a clean output folder, so
# that an edited sweep file is not refused as another sweep.
if(RUBSIM_BUILD_TESTS)
  enable_testing()
  set(studies ${PROJECT_SOURCE_DIR}/examples/studies)
  set(studies_out ${CMAKE_BINARY_DIR}/examples)
  # example_sweep_<name>: `rubsim sweep studies/<name>.sweep.yaml -j 2` into a folder that
  # example_sweep_<name>_clean removes first; the sweep is a fixture of the tests reading it.
  function(rubsim_example_sweep name)
    add_test(NAME example_sweep_${name}_clean
             COMMAND ${CMAKE_COMMAND} -E rm -rf ${studies_out}/${name}_sweep)
    set_tests_properties(example_sweep_${name}_clean PROPERTIES
                         FIXTURES_SETUP example_sweep_${name}_clean LABELS example)
    add_test(NAME example_sweep_${name}
             COMMAND rubsim sweep ${studies}/${name}.sweep.yaml -o ${studies_out}/${name}_sweep
                     -j 2 --quiet)
    set_tests_properties(example_sweep_${name} PROPERTIES
                         FIXTURES_REQUIRED example_sweep_${name}_clean
                         FIXTURES_SETUP example_sweep_${name} TIMEOUT 300 LABELS example)
  endfunction()
  rubsim_example_sweep(disk_in_ring)
  # The cascade's robustness to errors in its plant model (9 cases of the 500 rpm controlled run).
  rubsim_example_sweep(rig12_robustness)
  add_test(NAME example_runup_jeffcott
           COMMAND rubsim run ${studies}/jeffcott_runup.yaml -o ${studies_out}/jeffcott_runup.h5
                   --quiet)
  set_tests_properties(example_runup_jeffcott PROPERTIES
                       FIXTURES_SETUP example_runup_jeffcott TIMEOUT 300 LABELS example)
  add_test(NAME example_runup_jeffcott_analysis
           COMMAND rubsim runup ${studies_out}/jeffcott_runup.h5
                   --rub "{disk_frame: jeffcott/node1, ring_frame: ring, contact: rub, clearance: 0.5e-3}"
                   -o ${studies_out}/jeffcott_runup.csv)
  set_tests_properties(example_runup_jeffcott_analysis PROPERTIES
                       FIXTURES_REQUIRED example_runup_jeffcott TIMEOUT 120 LABELS example)
  # The thesis' speeding-up experiment [T 4.1.3] on the 40 mm rig, with a run-down.
  add_test(NAME example_runup_rig40
           COMMAND rubsim run ${studies}/rig40_runup.yaml -o ${studies_out}/rig40_runup.h5 --quiet)
  set_tests_properties(example_runup_rig40 PROPERTIES
                       FIXTURES_SETUP example_runup_rig40 TIMEOUT 300 LABELS example)
  add_test(NAME example_runup_rig40_analysis
           COMMAND rubsim runup ${studies_out}/rig40_runup.h5
                   --rub "{disk_frame: rotor/node15, ring_frame: ring/plane, contact: rub, clearance: 0.3e-3}"
                   -o ${studies_out}/rig40_runup.csv)
  set_tests_properties(example_runup_rig40_analysis PROPERTIES
                       FIXTURES_REQUIRED example_runup_rig40 TIMEOUT 120 LABELS example)
  # ... and its controlled twin (the active auxiliary bearing, 6 s at dt = 2e-5 s).
  add_test(NAME example_runup_rig40_controlled
           COMMAND rubsim run ${studies}/rig40_runup_controlled.yaml
                   -o ${studies_out}/rig40_runup_controlled.h5 --quiet)
  set_tests_properties(example_runup_rig40_controlled PROPERTIES TIMEOUT 600 LABELS example)
endif()
