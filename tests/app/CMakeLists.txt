# tests of app/: the scenario reader and the `rubsim` program.
rubsim_add_test(test_app SOURCES test_scenario.cpp test_modal.cpp test_twin.cpp test_measurement.cpp
                LIBS rubsim_app_lib rubsim_test_support rubsim::hdf5)
target_compile_definitions(test_app PRIVATE RUBSIM_EXE="$<TARGET_FILE:rubsim>"
                           RUBSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_app rubsim)

# Every example scenario runs to its end with exit code 0 (examples/README.md).
file(GLOB rubsim_example_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.yaml)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
foreach(scenario ${rubsim_example_scenarios})
  get_filename_component(example ${scenario} NAME_WE)
  add_test(NAME example_${example}
           COMMAND rubsim run ${scenario} -o ${CMAKE_BINARY_DIR}/examples/${example}.h5 --quiet)
  set_tests_properties(example_${example} PROPERTIES TIMEOUT 120 LABELS example)
endforeach()

# The C++ rotor-rub example, in its short CI form (load at 0.2 s, end at 0.4 s).
add_test(NAME example_rotor_rub
         COMMAND example_rotor_rub ${CMAKE_BINARY_DIR}/examples/rotor_rub_ci.h5 0.2 0.4)
set_tests_properties(example_rotor_rub PROPERTIES LABELS example TIMEOUT 300)

# `rubsim modal` on the rig scenarios (they also run above, as 0.05 s time simulations).
foreach(rig rig12 rig40)
  add_test(NAME modal_${rig}
           COMMAND rubsim modal ${PROJECT_SOURCE_DIR}/examples/${rig}.yaml
                   -o ${CMAKE_BINARY_DIR}/examples/${rig}_modal.h5 --quiet)
  set_tests_properties(modal_${rig} PROPERTIES TIMEOUT 120 LABELS example)
endforeach()

# Parameter studies (issue 8): sweep files, `rubsim sweep` locally (-j) and under mpirun, resume
# after a kill, regime maps of the Jeffcott rotor, run-up / run-down analysis.
rubsim_add_test(test_app_sweep SOURCES test_sweep.cpp test_sweep_map.cpp test_runup.cpp
                LIBS rubsim_app_lib rubsim::hdf5)
target_compile_definitions(test_app_sweep PRIVATE RUBSIM_EXE="$<TARGET_FILE:rubsim>"
                           RUBSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
if(RUBSIM_WITH_MPI AND RUBSIM_MPIEXEC)
  # `mpirun --allow-run-as-root --oversubscribe -np 2 rubsim sweep ...` (CI runs as root).
  target_compile_definitions(test_app_sweep PRIVATE RUBSIM_TEST_MPIEXEC="${RUBSIM_MPIEXEC}")
endif()
add_dependencies(test_app_sweep rubsim)

# scripts/plot_regime_map.py on the summary of the CI example sweep (examples/CMakeLists.txt):
# PNGs of the expected pixel size, errors that name the file. Debian's /usr/bin/python3 with
# python3-h5py, python3-matplotlib, python3-numpy (a missing module FAILS, scripts/setup).
add_test(NAME app_plot_regime_map
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_regime_map.py
                 ${PROJECT_SOURCE_DIR}/scripts
                 ${CMAKE_BINARY_DIR}/examples/disk_in_ring_sweep/summary.h5
                 ${CMAKE_CURRENT_BINARY_DIR}/regime_map_png)
set_tests_properties(app_plot_regime_map PROPERTIES
                     FIXTURES_REQUIRED example_sweep_disk_in_ring TIMEOUT 300 LABELS scripts)

# `rubsim plot` and `rubsim compare` (app/script_commands.h) on the short rub runs and the modal
# file of tests/scripts (fixture scripts_rub): the same PNGs and tables as the scripts, the
# arguments passed through, a missing interpreter or module reported (exit 1).
add_test(NAME app_script_commands
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_script_commands.py
                 $<TARGET_FILE:rubsim> ${PROJECT_SOURCE_DIR}/scripts
                 ${CMAKE_BINARY_DIR}/tests/scripts/rub_u.h5
                 ${CMAKE_BINARY_DIR}/tests/scripts/rub_c.h5
                 ${CMAKE_BINARY_DIR}/tests/scripts/rig12_modal.h5
                 ${CMAKE_CURRENT_BINARY_DIR}/script_commands_out)
set_tests_properties(app_script_commands PROPERTIES
                     FIXTURES_REQUIRED scripts_rub TIMEOUT 600 LABELS scripts)

# `rubsim check` reads and builds every example scenario and every case of every study.
file(GLOB rubsim_study_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/studies/*.yaml)
add_test(NAME app_check_examples
         COMMAND rubsim check ${rubsim_example_scenarios} ${rubsim_study_files})
set_tests_properties(app_check_examples PROPERTIES TIMEOUT 120 LABELS example)

# examples/README.md's "what to look for" of every example scenario, asserted.
rubsim_add_test(test_app_examples SOURCES test_examples.cpp LIBS rubsim_app_lib rubsim_test_support)

# Result files (docs/hdf5-layout.md): the layout against its table, byte-reproducible files (cmp),
# the rub state streamed (a live SWMR reader sees it grow), SIGINT / SIGTERM / SIGKILL mid-run
# and a second signal, on the 12 mm rig's rub scenarios.
add_test(NAME app_result_files
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_result_files.py
                 $<TARGET_FILE:rubsim> ${PROJECT_SOURCE_DIR}/examples
                 ${PROJECT_SOURCE_DIR}/docs/hdf5-layout.md ${CMAKE_CURRENT_BINARY_DIR}/result_files)
set_tests_properties(app_result_files PROPERTIES TIMEOUT 900 LABELS scripts)
