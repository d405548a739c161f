# corvid_lgp: the LGP layer — geometric vocabulary and PDDL-to-LGP translation, symbolic
# successors, multi-bound tree search, trajectory files and their physics check.
find_package(nlohmann_json REQUIRED)
file(GLOB CORVID_LGP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(corvid_lgp ${CORVID_LGP_SOURCES})
target_link_libraries(corvid_lgp PUBLIC corvid_common nlohmann_json::nlohmann_json Threads::Threads)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(corvid_lgp PUBLIC Eigen3::Eigen)
