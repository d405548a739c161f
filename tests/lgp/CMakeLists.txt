corvid_add_test(test_lgp_mbts SOURCES test_mbts.cpp LIBS corvid_lgp)
corvid_add_test(test_lgp_verify SOURCES test_verify.cpp LIBS corvid_lgp)
