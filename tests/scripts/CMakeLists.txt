# tests of scripts/plot.py and scripts/compare.py (issue 6): real short runs of the disk-in-ring
# scenario, then the Python test on their HDF5 files. Runs with Debian's /usr/bin/python3; if
# python3-h5py, python3-matplotlib or python3-numpy is missing the test FAILS (scripts/setup).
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

add_test(NAME scripts_plot_compare
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py
                 ${PROJECT_SOURCE_DIR}/scripts ${scripts_out}/ring.h5 ${scripts_out}/ring_b.h5
                 ${scripts_out}/png)
set_tests_properties(scripts_plot_compare PROPERTIES
                     FIXTURES_REQUIRED scripts_ring TIMEOUT 300 LABELS scripts)
