# app/ targets: the scenario-file reader (rubsim_app_lib, with the rotor section and the modal
# analysis of `rubsim modal`), the parameter studies (sweep files, rub analysis of result files,
# run-up / run-down; `rubsim sweep`, `rubsim runup`) and the `rubsim` command-line program.
# rubsim_app_lib is installed as rubsim::scenario (the scenario reader for C++ and Python users).
rubsim_add_library(rubsim_app_lib EXPORT scenario HEADERS app
  SOURCES scenario.cpp rotor_scenario.cpp modal_command.cpp rub_analysis.cpp sweep.cpp
          interrupt.cpp measurement.cpp
  PUBLIC rubsim_engine rubsim_rotor_kernels rubsim_rotor
  PRIVATE_HEADERS app/scenario_yaml.h
  PRIVATE yaml-cpp rubsim::hdf5)

# `rubsim sweep` distributes cases over MPI ranks when Open MPI (or another MPI) is found
# (Debian: libopenmpi-dev, openmpi-bin); without it the command runs local threads only.
find_package(MPI COMPONENTS C QUIET)
find_package(Threads REQUIRED)

add_executable(rubsim main.cpp sweep_command.cpp script_commands.cpp measured_command.cpp
               animate_command.cpp)
target_link_libraries(rubsim PRIVATE rubsim_app_lib CLI11::CLI11 Threads::Threads rubsim_flags)
# `rubsim plot` / `rubsim compare` run the scripts of the source tree (app/script_commands.h).
target_compile_definitions(rubsim PRIVATE RUBSIM_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
install(TARGETS rubsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
if(MPI_C_FOUND)
  target_link_libraries(rubsim PRIVATE MPI::MPI_C)
  # The C API only (Open MPI's and MPICH's mpi.h pull in the deprecated C++ bindings otherwise).
  target_compile_definitions(rubsim PRIVATE RUBSIM_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  message(STATUS "rubsim sweep: MPI found (${MPI_C_LIBRARIES}), mpirun: ${MPIEXEC_EXECUTABLE}")
else()
  message(STATUS "rubsim sweep: MPI not found, local threads only")
endif()
# For tests/app: whether `rubsim` was built with MPI, and the launcher.
set(RUBSIM_WITH_MPI ${MPI_C_FOUND} PARENT_SCOPE)
set(RUBSIM_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)
