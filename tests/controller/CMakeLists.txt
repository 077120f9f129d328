# tests of controller/
rubsim_add_test(test_controller SOURCES test_pid.cpp LIBS rubsim_controller)
