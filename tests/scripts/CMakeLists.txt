# tests of scripts/plot.py, scripts/compare.py and scripts/plot_campbell.py (issue 6): real short
# runs of the disk-in-ring scenario and of the 12 mm rig's rub scenario (uncontrolled and on the
# active auxiliary bearing, to 1.2 s: the load at 1.0 s), `rubsim modal` of the 12 mm rig, then
# the Python test on their files. Runs with Debian's /usr/bin/python3; if python3-h5py,
# python3-matplotlib or python3-numpy is missing the test FAILS (scripts/setup). The rub runs
# and the modal file are also the inputs of tests/app's app_script_commands (fixture
# scripts_rub).
set(scripts_out ${CMAKE_CURRENT_BINARY_DIR})

# A: the example as it is; B: the same scenario at half the time step (a second, different run).
add_test(NAME scripts_run_ring_a
         COMMAND rubsim run ${PROJECT_SOURCE_DIR}/examples/disk_in_ring.yaml
                 -o ${scripts_out}/ring.h5 --quiet)
add_test(NAME scripts_run_ring_b
         COMMAND rubsim run ${PROJECT_SOURCE_DIR}/examples/disk_in_ring.yaml
                 -o ${scripts_out}/ring_b.h5 --dt 5.0e-5 --quiet)
set_tests_properties(scripts_run_ring_a scripts_run_ring_b PROPERTIES
                     FIXTURES_SETUP scripts_ring TIMEOUT 120 LABELS scripts)

# The rub scenarios, short: 0.45 s after the load (the backward whirl sets in about 0.2 s after it).
add_test(NAME scripts_run_rub_uncontrolled
         COMMAND rubsim run ${PROJECT_SOURCE_DIR}/examples/rig12_500rpm_uncontrolled.yaml
                 -o ${scripts_out}/rub_u.h5 --t-end 1.45 --quiet)
add_test(NAME scripts_run_rub_controlled
         COMMAND rubsim run ${PROJECT_SOURCE_DIR}/examples/rig12_500rpm_controlled.yaml
                 -o ${scripts_out}/rub_c.h5 --t-end 1.45 --quiet)
add_test(NAME scripts_modal_rig12
         COMMAND rubsim modal ${PROJECT_SOURCE_DIR}/examples/rig12.yaml
                 -o ${scripts_out}/rig12_modal.h5 --quiet)
set_tests_properties(scripts_run_rub_uncontrolled scripts_run_rub_controlled scripts_modal_rig12
                     PROPERTIES FIXTURES_SETUP scripts_rub TIMEOUT 300 LABELS scripts)

add_test(NAME scripts_plot_compare
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py
                 ${PROJECT_SOURCE_DIR}/scripts ${scripts_out}/ring.h5 ${scripts_out}/ring_b.h5
                 ${scripts_out}/rub_u.h5 ${scripts_out}/rub_c.h5 ${scripts_out}/rig12_modal.h5
                 ${scripts_out}/png)
set_tests_properties(scripts_plot_compare PROPERTIES
                     FIXTURES_REQUIRED "scripts_ring;scripts_rub" TIMEOUT 600 LABELS scripts)

# controller/tools/tracking_circle (the tracking runs of [T 2.6.1] to HDF5) and plot.py --what
# tracking: the test runs the tool short itself (to 0.2 s, a second) and checks its printed
# numbers against the files.
add_test(NAME scripts_tracking
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_tracking.py
                 $<TARGET_FILE:tracking_circle> ${PROJECT_SOURCE_DIR}/scripts
                 ${scripts_out}/tracking)
set_tests_properties(scripts_tracking PROPERTIES TIMEOUT 300 LABELS "scripts;controller")

# Bad input never crashes: scripts/fuzz_scenarios.py replaces every third value of four example
# files by -1, 0, 1e300, nan, inf, a string, a list, a map and null (and removes each key), runs
# each mutant for 5 ms and fails on a signal, an uncaught exception, a bad-input error without
# the file's name, or a finished run whose summary is not finite (729 runs, 20 s). The
# full campaign over every example (`--every 1`) found nothing else (docs/user-guide.md).
add_test(NAME scripts_fuzz_scenarios
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/fuzz_scenarios.py
                 --rubsim $<TARGET_FILE:rubsim> --every 3 --work ${scripts_out}/fuzz
                 ${PROJECT_SOURCE_DIR}/examples/oscillator.yaml
                 ${PROJECT_SOURCE_DIR}/examples/disk_in_ring.yaml
                 ${PROJECT_SOURCE_DIR}/examples/spinning_top.yaml
                 ${PROJECT_SOURCE_DIR}/examples/rig12_500rpm_controlled.yaml)
set_tests_properties(scripts_fuzz_scenarios PROPERTIES TIMEOUT 600 LABELS scripts)
# ... and the campaign can fail: on a stand-in that crashes it must exit 1.
add_test(NAME scripts_fuzz_detects_a_crash
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/fuzz_scenarios.py
                 --rubsim ${CMAKE_CURRENT_SOURCE_DIR}/crashing_rubsim.sh --every 50
                 --work ${scripts_out}/fuzz_crash ${PROJECT_SOURCE_DIR}/examples/oscillator.yaml)
set_tests_properties(scripts_fuzz_detects_a_crash PROPERTIES WILL_FAIL TRUE TIMEOUT 60
                     LABELS scripts)
# The same for sweep files, through `rubsim check` (which builds every case): every second value
# of the studies' sweep files (the full campaign, 1553 mutants, found nothing).
file(GLOB rubsim_sweep_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/studies/*.sweep.yaml)
add_test(NAME scripts_fuzz_sweeps
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/fuzz_scenarios.py
                 --rubsim $<TARGET_FILE:rubsim> --command check --every 2
                 --work ${scripts_out}/fuzz_sweeps ${rubsim_sweep_files})
set_tests_properties(scripts_fuzz_sweeps PROPERTIES TIMEOUT 600 LABELS scripts)

# Measured records (issue 19, docs/measurement-format.md): a measured-style record of the short
# 12 mm rub run (fixture scripts_rub) through `rubsim measured`, compare.py --map and plot.py
# --overlay --map; signals.py against computations written out in the test; and the worked
# example of examples/measured (its stand-in record made by make_standin.py, then the workflow).
add_test(NAME scripts_measured
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_measured.py
                 $<TARGET_FILE:rubsim> ${PROJECT_SOURCE_DIR}/scripts
                 ${PROJECT_SOURCE_DIR}/examples/measured ${scripts_out}/rub_u.h5
                 ${scripts_out}/measured)
set_tests_properties(scripts_measured PROPERTIES
                     FIXTURES_REQUIRED scripts_rub TIMEOUT 600 LABELS scripts)
add_test(NAME example_measured
         COMMAND ${PROJECT_SOURCE_DIR}/examples/measured/run_example $<TARGET_FILE:rubsim>
                 ${scripts_out}/example_measured)
set_tests_properties(example_measured PROPERTIES TIMEOUT 600 LABELS "example;scripts")

# The layer order (docs/decisions/0008-layers.md): the tree follows it, and a deliberate
# violation in a scratch copy is reported.
add_test(NAME scripts_layers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.py
                 ${PROJECT_SOURCE_DIR}/scripts ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts_layers PROPERTIES TIMEOUT 60 LABELS scripts)

# The code of docs/user-guide.md's rotor walkthrough is the compiled examples/custom_rotor.cpp.
add_test(NAME scripts_user_guide_code
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/doc_code.py
                 ${PROJECT_SOURCE_DIR}/docs/user-guide.md)
set_tests_properties(scripts_user_guide_code PROPERTIES TIMEOUT 60 LABELS scripts)

# Animation (issue 26): `rubsim animate` on the short rub run (Craig-Bampton rotor, mounted ring),
# a short run of the hammer catch on the active auxiliary bearing (full FE rotor, the linkage, the
# sensors and actuators; to 0.05 s, before the impact), the controlled rub run (the linkage
# moving), a short Hunt-Crossley run and the disk in a ring; the XDMF resolved with xml.etree + h5py
# (scripts_animate), read and rendered by ParaView (scripts_animate_paraview), orbit movies
# counted frame by frame (scripts_movie). The last two are skipped (exit 77, a SKIPPED line)
# where the optional paraview / ffmpeg packages of scripts/setup are missing.
add_test(NAME scripts_run_hammer_controlled
         COMMAND rubsim run ${PROJECT_SOURCE_DIR}/examples/rig12_600rpm_hammer_controlled.yaml
                 -o ${scripts_out}/hammer_c.h5 --t-end 0.05 --quiet)
set_tests_properties(scripts_run_hammer_controlled PROPERTIES
                     FIXTURES_SETUP scripts_hammer TIMEOUT 120 LABELS scripts)
# The Hunt-Crossley rub contact (a force element), short: the rotor in the ring from 4 ms.
add_test(NAME scripts_run_hunt_crossley
         COMMAND rubsim run ${CMAKE_CURRENT_SOURCE_DIR}/rig12_hammer_hunt_crossley.yaml
                 -o ${scripts_out}/hc.h5 --t-end 0.03 --quiet)
set_tests_properties(scripts_run_hunt_crossley PROPERTIES
                     FIXTURES_SETUP scripts_hunt_crossley TIMEOUT 120 LABELS scripts)
add_test(NAME scripts_animate
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_animate.py $<TARGET_FILE:rubsim>
                 ${scripts_out}/rub_u.h5 ${scripts_out}/rub_c.h5 ${scripts_out}/hammer_c.h5
                 ${scripts_out}/hc.h5 ${scripts_out}/ring.h5 ${scripts_out}/rig12_modal.h5
                 ${scripts_out}/animate)
set_tests_properties(scripts_animate PROPERTIES
                     FIXTURES_REQUIRED "scripts_ring;scripts_rub;scripts_hammer;scripts_hunt_crossley"
                     TIMEOUT 300 LABELS scripts)
add_test(NAME scripts_animate_paraview
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_animate_paraview.py
                 $<TARGET_FILE:rubsim> ${scripts_out}/rub_u.h5 ${scripts_out}/hammer_c.h5
                 ${scripts_out}/animate_paraview)
set_tests_properties(scripts_animate_paraview PROPERTIES
                     FIXTURES_REQUIRED "scripts_rub;scripts_hammer" TIMEOUT 300
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE LABELS scripts)
add_test(NAME scripts_movie
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_movie.py
                 ${PROJECT_SOURCE_DIR}/scripts ${scripts_out}/rub_u.h5 ${scripts_out}/movie)
set_tests_properties(scripts_movie PROPERTIES
                     FIXTURES_REQUIRED scripts_rub TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS scripts)

# scripts/demo (the README's main command) as CI runs it: the twin pair of [T 4.2.2] shortened to
# 1.2 s (the load at 1.0 s), the twin comparison printed, the PNG checked to exist and be no blank.
add_test(NAME scripts_demo
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_demo.py
                 ${PROJECT_SOURCE_DIR}/scripts $<TARGET_FILE:rubsim> ${scripts_out}/demo 1.2)
set_tests_properties(scripts_demo PROPERTIES TIMEOUT 600 LABELS scripts)
