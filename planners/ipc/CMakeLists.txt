# corvid_external: external IPC planners behind the TaskPlanner interface (process runner,
# plan files, presets) and skeleton streams by forbid-plan reformulation.
file(GLOB CORVID_EXTERNAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(corvid_external ${CORVID_EXTERNAL_SOURCES})
target_link_libraries(corvid_external PUBLIC corvid_planners corvid_export corvid_pddl corvid_common)
target_compile_definitions(corvid_external PRIVATE CORVID_SOURCE_DIR="${CORVID_SOURCE_DIR}")

# The npm `strips` planner behind scripts/strips-planner/strips-planner.js: installed at build
# time from the committed package-lock.json (`npm ci`), never at test time.
find_program(CORVID_NPM npm)
set(CORVID_STRIPS_DIR ${CORVID_SOURCE_DIR}/scripts/strips-planner)
if(CORVID_NPM)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/strips-planner.stamp
    COMMAND ${CMAKE_COMMAND} -DNPM=${CORVID_NPM} -DDIR=${CORVID_STRIPS_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/strips-planner.stamp
    DEPENDS ${CORVID_STRIPS_DIR}/package.json ${CORVID_STRIPS_DIR}/package-lock.json
            ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.cmake
    COMMENT "npm ci: the strips planner (scripts/strips-planner)"
    VERBATIM)
  add_custom_target(corvid_strips_planner ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/strips-planner.stamp)
else()
  message(STATUS "npm not found: the strips planner tests will be skipped")
endif()
