# tests of engine/
rubsim_add_test(test_h5_series SOURCES test_h5_series.cpp LIBS rubsim_h5)
rubsim_add_test(test_engine SOURCES test_step.cpp test_model.cpp test_linear_body.cpp test_time_function.cpp
                LIBS rubsim_test_support)

target_sources(test_engine PRIVATE $<TARGET_OBJECTS:rubsim_malloc_counter>)
rubsim_add_test(test_control SOURCES test_control.cpp LIBS rubsim_elements)
target_sources(test_control PRIVATE $<TARGET_OBJECTS:rubsim_malloc_counter>)
# Oracles of the constraint rows, the fixed joints, the factorisation and the output columns.
rubsim_add_test(test_engine_oracles SOURCES test_rows.cpp test_factor.cpp test_output.cpp
                LIBS rubsim_test_support)
