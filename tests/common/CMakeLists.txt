corvid_add_test(test_common SOURCES test_args.cpp test_diagnostics.cpp LIBS corvid_common)
