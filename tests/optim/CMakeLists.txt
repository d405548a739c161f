corvid_add_test(test_optim SOURCES test_solver.cpp test_finite_difference.cpp LIBS corvid_optim)
