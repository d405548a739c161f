# The viewer tests: `corvid view` pages opened in headless Chromium (Debian's chromium).
find_program(CORVID_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CORVID_DEBIAN_PYTHON OR NOT TARGET corvid_viewer)
  message(WARNING "tests/viewer: needs /usr/bin/python3 and the viewer module; skipped")
  return()
endif()
add_test(NAME viewer.chromium
         COMMAND ${CMAKE_COMMAND} -E env CORVID=$<TARGET_FILE:corvid>
                 ${CORVID_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer.py)
set_tests_properties(viewer.chromium PROPERTIES TIMEOUT 300)
