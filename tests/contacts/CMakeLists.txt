# tests of contacts/
rubsim_add_test(test_contacts_prox
  SOURCES test_prox.cpp test_prox_solver.cpp test_fclib.cpp
  LIBS rubsim_contacts)
# The semi-smooth Newton solver (contacts/newton_solver.h).
rubsim_add_test(test_contacts_newton SOURCES test_newton.cpp LIBS rubsim_contacts)

# The no-allocation check needs the kernels themselves compiled with EIGEN_RUNTIME_NO_MALLOC
# (Eigen's check is inline code in the caller), so this test builds its own copy of the kernel
# sources instead of linking rubsim_contacts.
get_target_property(rubsim_contact_kernel_dir rubsim_contacts SOURCE_DIR)
get_target_property(rubsim_contact_kernel_sources rubsim_contacts SOURCES)
list(TRANSFORM rubsim_contact_kernel_sources PREPEND "${rubsim_contact_kernel_dir}/")
rubsim_add_test(test_contacts_no_malloc
  SOURCES test_prox_no_malloc.cpp ${rubsim_contact_kernel_sources}
  LIBS Eigen3::Eigen rubsim::hdf5)
# Eigen's check is an eigen_assert, compiled out by NDEBUG: keep assertions on in this target.
target_compile_definitions(test_contacts_no_malloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_contacts_no_malloc PRIVATE -UNDEBUG)

# The regularised (Hunt-Crossley) contact element; its allocation check holds the executable's
# only malloc override, so it is an executable of its own.
rubsim_add_test(test_contacts_regularised SOURCES test_regularised.cpp
                LIBS rubsim_elements rubsim_elements)
rubsim_add_test(test_contacts_regularised_alloc SOURCES test_regularised_no_malloc.cpp
                LIBS rubsim_elements)

target_sources(test_contacts_regularised_alloc PRIVATE $<TARGET_OBJECTS:rubsim_malloc_counter>)

# Oracles of the contact geometry kernels (contacts/geometry.h).
rubsim_add_test(test_contacts_geometry SOURCES test_geometry.cpp LIBS rubsim_contacts)
