find_package(fcl REQUIRED)
corvid_add_test(test_collision
  SOURCES test_distance_values.cpp test_distance_jacobian.cpp test_broad_phase.cpp test_threads.cpp
  LIBS corvid_collision fcl)
