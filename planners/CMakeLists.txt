# corvid_planners: built-in task planners. Needs only the GroundTask contract
# (translators/task/ground_task.hpp, header-only) and corvid_common.
add_library(corvid_planners
  task_planner.cpp
  planner_catalogue.cpp
  builtin_planner.cpp
  search/search_task.cpp
  search/successor_generator.cpp
  search/state_registry.cpp
  search/eager_search.cpp
  search/lazy_search.cpp
  search/breadth_first_search.cpp
  search/anytime_search.cpp
  heuristics/relaxed_task.cpp
  heuristics/blind_heuristic.cpp
  heuristics/relaxation_heuristic.cpp
  heuristics/lmcut_heuristic.cpp
  plan_text.cpp)
target_include_directories(corvid_planners PUBLIC ${CORVID_SOURCE_DIR} ${CORVID_SOURCE_DIR}/src)
target_link_libraries(corvid_planners PUBLIC corvid_common)

# External IPC planners (planners/ipc) bring their own CMakeLists.txt.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ipc/CMakeLists.txt)
  add_subdirectory(ipc)
endif()
