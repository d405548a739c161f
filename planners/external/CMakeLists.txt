# corvid_external: external IPC planners behind the TaskPlanner interface (process runner,
# plan files, presets) and skeleton streams by forbid-plan reformulation.
file(GLOB CORVID_EXTERNAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(corvid_external ${CORVID_EXTERNAL_SOURCES})
target_link_libraries(corvid_external PUBLIC corvid_planners corvid_export corvid_pddl corvid_common)
target_compile_definitions(corvid_external PRIVATE CORVID_SOURCE_DIR="${CORVID_SOURCE_DIR}")
