# corvid_export: the PDDL writer of the lifted AST and the export transformations (symbolic
# part of LGP domains, compatibility compilation for weaker planners).
file(GLOB CORVID_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(corvid_export ${CORVID_EXPORT_SOURCES})
target_link_libraries(corvid_export PUBLIC corvid_pddl corvid_common)
