# rubsim_contact_kernels: prox operators, prox and semi-smooth Newton solvers, the ContactProblem
# and its fclib I/O, contact geometry kernels (gap, normal, tangents). Knows nothing of Model or
# Data.
add_library(rubsim_contact_kernels
  contact_problem.cpp
  prox.cpp
  prox_solver.cpp
  geometry.cpp
  fclib_io.cpp
  newton_solver.cpp
)
target_link_libraries(rubsim_contact_kernels PUBLIC Eigen3::Eigen rubsim_hdf5 PRIVATE rubsim_flags)

# rubsim_contacts: contact elements pairing two contours and the regularised (Hunt-Crossley)
# contact force element (on top of the engine).
add_library(rubsim_contacts contact_elements.cpp regularised.cpp)
target_link_libraries(rubsim_contacts PUBLIC rubsim_engine PRIVATE rubsim_flags)
