# corvid_pathopt: the time-discretised path problem of a skeleton and its bounds P1-P3.
add_library(corvid_pathopt
  skeleton.cpp path_options.cpp path_layout.cpp path_term.cpp features_motion.cpp
  features_pose.cpp features_contact.cpp features_curvature.cpp path_problem.cpp bound.cpp
  ompl_init.cpp)
target_include_directories(corvid_pathopt PUBLIC ${CORVID_SOURCE_DIR}/src)
target_link_libraries(corvid_pathopt PUBLIC corvid_optim corvid_geometry corvid_collision)
# OMPL (RRTConnect for the optional collision-free P3 initialisation, ompl_init.cpp).
find_package(ompl REQUIRED)
target_include_directories(corvid_pathopt SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(corvid_pathopt PRIVATE ${OMPL_LIBRARIES})

# corvid_bench_pathopt: bound solve times on the two-arm grasp-and-place scene.
if(CORVID_BUILD_BENCHMARKS AND TARGET corvid_io)
  add_subdirectory(bench)
endif()
