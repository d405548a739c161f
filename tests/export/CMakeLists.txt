if(TARGET corvid_export AND TARGET corvid_external)
  corvid_add_test(test_export
    SOURCES test_export_roundtrip.cpp task_equivalence.cpp
    LIBS corvid_export corvid_external corvid_pddl)
endif()
