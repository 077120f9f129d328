# Physics tests: analytical solutions, invariants (tests/support/models.h factories).
rubsim_add_test(test_physics
  SOURCES test_bouncing_ball.cpp test_friction.cpp test_joints.cpp test_spatial.cpp test_ring.cpp
          test_explicit_forces.cpp
  LIBS rubsim_test_support rubsim_elements rubsim_elements)
