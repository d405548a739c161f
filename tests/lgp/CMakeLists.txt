corvid_add_test(test_lgp_mbts SOURCES test_mbts.cpp LIBS corvid_lgp)
corvid_add_test(test_lgp_verify SOURCES test_verify.cpp LIBS corvid_lgp)
if(TARGET corvid_pddl)
  corvid_add_test(test_lgp_translate SOURCES test_translate.cpp LIBS corvid_lgp corvid_pddl)
endif()
if(TARGET corvid_pathopt AND TARGET corvid_io AND TARGET corvid_pddl)
  corvid_add_test(test_lgp_puzzles SOURCES test_puzzles.cpp
                  LIBS corvid_lgp corvid_pathopt corvid_io corvid_pddl)
endif()
