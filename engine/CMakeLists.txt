# engine/ targets
# rubsim_h5: HDF5 time-history writer in the h5plotserie layout (h5_series.h); no Model/Data.
add_library(rubsim_h5 h5_series.cpp)
target_link_libraries(rubsim_h5 PUBLIC rubsim_hdf5 Eigen3::Eigen PRIVATE rubsim_flags)

# rubsim_engine: Model, Data, the step pipeline, factorisation, Delassus system, output.
add_library(rubsim_engine
  time_function.cpp
  model_builder.cpp
  data.cpp
  factor.cpp
  kinematics.cpp
  dynamics.cpp
  delassus.cpp
  contact_solve.cpp
  integrator.cpp
  control.cpp
  step.cpp
  output.cpp
  simulate.cpp
)
target_link_libraries(rubsim_engine PUBLIC rubsim_contact_kernels rubsim_h5 Eigen3::Eigen
                      PRIVATE rubsim_suitesparse rubsim_flags)
