# tests of rotor/
rubsim_add_test(test_rotor_beam_element SOURCES test_beam_element.cpp LIBS rubsim_rotor)
rubsim_add_test(test_rotor_shaft SOURCES test_shaft.cpp LIBS rubsim_rotor)
rubsim_add_test(test_rotor_modal SOURCES test_modal.cpp LIBS rubsim_rotor)
rubsim_add_test(test_rotor_rigs SOURCES test_rigs.cpp LIBS rubsim_rotor)
