# corvid_pddl: PDDL lexer/parser (pddl/), normalisation and grounding (ground/), plan
# validation on the lifted task (validate/), and the loadTask entry point. No Ipopt/Eigen.
file(GLOB CORVID_PDDL_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/pddl/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ground/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/validate/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CORVID_PDDL_SOURCES EXCLUDE REGEX "fuzz_")
add_library(corvid_pddl ${CORVID_PDDL_SOURCES})
target_link_libraries(corvid_pddl PUBLIC corvid_common)

if(CORVID_FUZZ)
  # Coverage instrumentation for the library under test, the fuzzer driver for the target.
  target_compile_options(corvid_pddl PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  add_executable(fuzz_pddl_parser ${CMAKE_CURRENT_SOURCE_DIR}/pddl/fuzz_parser.cpp)
  target_compile_options(fuzz_pddl_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_pddl_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_pddl_parser PRIVATE corvid_pddl)
endif()

# Translators built on the lifted AST by other modules (PDDL export, PDDL-to-LGP) bring
# their own CMakeLists.txt.
foreach(sub export lgp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
