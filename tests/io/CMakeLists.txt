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

# `corvid scene check` end to end: a puzzle scene, and an error with file:line and exit code 3.
if(TARGET corvid)
  add_test(NAME scene_check_p1
           COMMAND corvid scene check ${CORVID_SOURCE_DIR}/problems/rss18/p1/scene.yaml)
  set_tests_properties(scene_check_p1 PROPERTIES PASS_REGULAR_EXPRESSION
    "14 degrees of freedom.*q\\[ 7\\] right_s0 +0\\.0800 +limits \\[-1\\.7017, 1\\.7017\\].*pairs in contact.*: 3\n.*table +redBall +\\+0\\.00000 m +contact")
  add_test(NAME scene_check_error
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:corvid>
                   -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/bad_parent.yaml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  set_tests_properties(scene_check_error PROPERTIES PASS_REGULAR_EXPRESSION
    "bad_parent\\.yaml:5:13: error: unknown parent frame 'shelf'.*exit=3")
endif()
