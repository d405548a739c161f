# corvid_lgp: the LGP layer — geometric vocabulary and PDDL-to-LGP translation, symbolic
# successors, multi-bound tree search, trajectory files and their physics check, and (when
# the path optimisation exists) the bound evaluator on top of it.
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
file(GLOB CORVID_LGP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CORVID_LGP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pathopt_evaluator.cpp)
list(REMOVE_ITEM CORVID_LGP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/stream_search.cpp)
add_library(corvid_lgp ${CORVID_LGP_SOURCES})
target_link_libraries(corvid_lgp PUBLIC corvid_common nlohmann_json::nlohmann_json Eigen3::Eigen
                      Threads::Threads)
if(TARGET corvid_pathopt)
  target_sources(corvid_lgp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pathopt_evaluator.cpp)
  target_link_libraries(corvid_lgp PUBLIC corvid_pathopt)
  target_compile_definitions(corvid_lgp PUBLIC CORVID_LGP_HAVE_PATHOPT=1)
endif()
# The skeleton-stream search (skeletons proposed by a task planner) needs the IPC adapter.
if(TARGET corvid_external)
  target_sources(corvid_lgp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/stream_search.cpp)
  target_link_libraries(corvid_lgp PUBLIC corvid_external)
  target_compile_definitions(corvid_lgp PUBLIC CORVID_LGP_HAVE_STREAMS=1)
endif()
