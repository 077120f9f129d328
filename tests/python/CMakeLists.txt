# The Python package's tests (pytest, Debian python3-pytest), one CTest test per file, run with
# the build tree's package (PYTHONPATH=build/python) and the `rubsim` program beside it; and the
# tutorial of docs/python.md, examples/python/tutorial.py.
set(rubsim_python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "RUBSIM_PROGRAM=$<TARGET_FILE:rubsim>"
  "RUBSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "MPLBACKEND=Agg")
foreach(name scenario views controller modal tools)
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${rubsim_python_env}" TIMEOUT 600
                       LABELS python)
endforeach()

add_test(NAME example_python_tutorial
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/tutorial.py
                 ${CMAKE_CURRENT_BINARY_DIR}/tutorial
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(example_python_tutorial PROPERTIES ENVIRONMENT "${rubsim_python_env}"
                     TIMEOUT 600 LABELS python)

# docs/python.md's code is the tested tutorial.
add_test(NAME scripts_python_guide_code
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/doc_code.py
                 ${PROJECT_SOURCE_DIR}/docs/python.md)
set_tests_properties(scripts_python_guide_code PROPERTIES TIMEOUT 60 LABELS scripts)

# The installed package: `cmake --install` into a scratch prefix, imported from there.
add_test(NAME python_installed_package
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/installed_package.py
                 ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/prefix
                 ${RUBSIM_PYTHON_INSTALL_DIR} ${PROJECT_SOURCE_DIR}/examples/bouncing_ball.yaml)
set_tests_properties(python_installed_package PROPERTIES TIMEOUT 300 LABELS python)
