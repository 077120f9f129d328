# C++ example programs (the YAML scenarios beside them are run by the `rubsim` program). They
# link the public targets only (no source-root include directory), as a user's program would.
add_executable(example_rotor_rub rotor_rub.cpp)
target_link_libraries(example_rotor_rub PRIVATE rubsim_rotor rubsim_flags)
add_executable(example_rub_scenarios rub_scenarios.cpp)
target_link_libraries(example_rub_scenarios PRIVATE rubsim_rotor rubsim_flags)
# A rotor built from scratch through the public API (rotor/model/rotor_model.h), run by CTest.
add_executable(example_custom_rotor custom_rotor.cpp)
target_link_libraries(example_custom_rotor PRIVATE rubsim::rubsim rubsim_flags)
# A user-written sampled controller (engine/control.h), run by CTest.
add_executable(example_custom_controller custom_controller.cpp)
target_link_libraries(example_custom_controller PRIVATE rubsim_controller rubsim_elements rubsim_flags)
if(RUBSIM_BUILD_TESTS)
  enable_testing()
  add_test(NAME example_custom_controller
           COMMAND example_custom_controller ${CMAKE_BINARY_DIR}/examples/custom_controller.h5)
  set_tests_properties(example_custom_controller PROPERTIES LABELS example TIMEOUT 120)
  # The summary force of each C++ rotor example is the largest la_N of its result file.
  foreach(ex rotor_rub custom_rotor)
    if(ex STREQUAL "rotor_rub")
      set(args ${CMAKE_BINARY_DIR}/examples/rotor_rub.h5 0.2 0.5)
    else()
      set(args ${CMAKE_BINARY_DIR}/examples/custom_rotor.h5 0.6)
    endif()
    add_test(NAME example_${ex}_force_is_file_la_N
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/scripts/test_example_force.py
                     $<TARGET_FILE:example_${ex}> rub ${args})
    set_tests_properties(example_${ex}_force_is_file_la_N PROPERTIES LABELS example TIMEOUT 300)
  endforeach()
  # The installed package: install into a scratch prefix, build examples/consumer against it,
  # same result file as the in-tree example (tests/scripts/test_consumer.sh).
  add_test(NAME example_consumer_installed_package
           COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/test_consumer.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/consumer-test 0.3)
  set_tests_properties(example_consumer_installed_package PROPERTIES LABELS example TIMEOUT 600
                       RUN_SERIAL ON)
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
