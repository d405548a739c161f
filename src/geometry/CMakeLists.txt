# corvid_geometry: scene model (frames, joints, shapes), kinematic switches, forward
# kinematics and Jacobians.
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(corvid_geometry
  pose.cpp shape.cpp joint.cpp frame.cpp scene.cpp scene_state.cpp kinematic_switch.cpp
  kinematics_hessian.cpp inertia.cpp)
target_include_directories(corvid_geometry PUBLIC ${CORVID_SOURCE_DIR}/src)
target_link_libraries(corvid_geometry PUBLIC Eigen3::Eigen)

# corvid_bench_geometry links corvid_io and corvid_collision, defined after this folder;
# CMake resolves the target names at generation time.
if(CORVID_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
