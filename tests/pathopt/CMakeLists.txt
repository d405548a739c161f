corvid_add_test(test_pathopt
  SOURCES test_jacobians.cpp test_physics.cpp test_slides.cpp test_throws.cpp test_ompl_init.cpp test_curvature.cpp test_stick_push.cpp
  LIBS corvid_pathopt corvid_io)
