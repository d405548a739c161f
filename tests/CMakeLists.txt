# One folder per module, each with its own CMakeLists.txt declaring its test executables.
# corvid_add_test(NAME SOURCES... LIBS ...) builds a GoogleTest executable and registers
# every test case with ctest (gtest_discover_tests), with the shared folder known to tests.
include(GoogleTest)
function(corvid_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE
    CORVID_SOURCE_DIR="${CORVID_SOURCE_DIR}"
    CORVID_SHARED_DIR="${CORVID_SHARED_DIR}"
    CORVID_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB CORVID_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${CORVID_TEST_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
