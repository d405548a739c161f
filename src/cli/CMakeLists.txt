# The `corvid` executable: main.cpp plus every cmd_*.cpp in this folder (each registers one
# subcommand), linked against every corvid library that exists.
file(GLOB CORVID_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(corvid main.cpp ${CORVID_COMMAND_SOURCES})
target_compile_definitions(corvid PRIVATE CORVID_VERSION="${PROJECT_VERSION}"
                           CORVID_SOURCE_DIR="${CORVID_SOURCE_DIR}")
target_link_libraries(corvid PRIVATE corvid_common Threads::Threads)
foreach(lib corvid_pddl corvid_export corvid_planners corvid_external corvid_geometry corvid_collision
            corvid_optim corvid_pathopt corvid_lgp corvid_io corvid_viewer)
  if(TARGET ${lib})
    target_link_libraries(corvid PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(corvid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
