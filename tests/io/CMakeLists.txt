corvid_add_test(test_io
  SOURCES test_scene_loader.cpp test_robots.cpp test_puzzle_scenes.cpp
  LIBS corvid_io corvid_collision)

# Both robots must pass urdfdom's own checker (Debian's liburdfdom-tools).
find_program(CHECK_URDF check_urdf)
if(CHECK_URDF)
  foreach(robot two_arm arm7)
    add_test(NAME check_urdf_${robot}
             COMMAND ${CHECK_URDF} ${CORVID_SOURCE_DIR}/problems/robots/${robot}.urdf)
    set_tests_properties(check_urdf_${robot} PROPERTIES
                         PASS_REGULAR_EXPRESSION "Successfully Parsed XML")
  endforeach()
endif()
