# rubsim_h5 (rubsim::h5): HDF5 time-history writer in the h5plotserie layout (h5_series.h); no
# Model/Data. rubsim_engine (rubsim::engine): Model, Data, the step pipeline, factorisation,
# Delassus system, output. engine/stages.h is the engine's own: staged privately, not installed;
# element authors include engine/element.h.
rubsim_add_library(rubsim_h5 EXPORT h5 HEADERS engine/h5_series.h SOURCES h5_series.cpp PUBLIC rubsim::hdf5)
rubsim_add_library(rubsim_engine EXPORT engine HEADERS engine
  SOURCES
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
  PUBLIC rubsim_contacts rubsim_h5
  PRIVATE_HEADERS engine/stages.h
  PRIVATE rubsim::suitesparse)
