# rubsim_contacts (rubsim::contacts): the contact kernels below the engine: prox operators, prox
# and semi-smooth Newton solvers, the ContactProblem and its fclib I/O, contact geometry kernels
# (gap, normal, tangents). Knows nothing of Model or Data. The contact elements are in elements/.
rubsim_add_library(rubsim_contacts EXPORT contacts HEADERS contacts
  SOURCES
    contact_problem.cpp
    prox.cpp
    prox_solver.cpp
    geometry.cpp
    fclib_io.cpp
    newton_solver.cpp
  PUBLIC rubsim::hdf5)
