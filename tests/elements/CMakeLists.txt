# tests of elements/ (and the contact element builders)
rubsim_add_test(test_elements SOURCES test_elements.cpp LIBS rubsim_elements rubsim_contacts)
