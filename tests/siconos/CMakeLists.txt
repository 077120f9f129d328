# Peer cross-check with Siconos (issue 6), CTest label "siconos":
#   ctest --test-dir build -L siconos --output-on-failure
# bench/siconos/siconos.cmake (included by tests/CMakeLists.txt) defines rubsim_siconos_peer only
# when Siconos is found; otherwise one test prints why and is reported as skipped.
if(TARGET rubsim_siconos_peer)
  add_executable(test_siconos test_siconos.cpp $<TARGET_OBJECTS:rubsim_test_main>)
  target_link_libraries(test_siconos PRIVATE Catch2::Catch2 rubsim_flags rubsim_siconos_peer)
  catch_discover_tests(test_siconos PROPERTIES LABELS siconos TIMEOUT 300
                       ENVIRONMENT OPENBLAS_NUM_THREADS=1)
else()
  set(script ${CMAKE_CURRENT_BINARY_DIR}/siconos_skipped.sh)
  if(RUBSIM_SICONOS)
    set(line "SKIPPED: Siconos not installed (${RUBSIM_SICONOS_REASON}).")
  else()
    set(line "SKIPPED: Siconos disabled (${RUBSIM_SICONOS_REASON}).")
  endif()
  file(WRITE ${script}
       "echo '${line}'\n"
       "echo 'The peer cross-check needs libsiconos-kernel-dev: run scripts/setup as root, then reconfigure.'\n"
       "exit 77\n")
  add_test(NAME siconos_cross_check COMMAND sh ${script})
  set_tests_properties(siconos_cross_check PROPERTIES SKIP_RETURN_CODE 77 LABELS siconos)
endif()
