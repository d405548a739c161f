# corvid_collision: signed distances of sphere-swept convex shapes with Jacobians (own GJK,
# libccd EPA/MPR for penetration), broad phase.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
add_library(corvid_collision support.cpp gjk.cpp signed_distance.cpp broad_phase.cpp pair_distances.cpp
  distance_hessian.cpp)
target_link_libraries(corvid_collision PUBLIC corvid_geometry PRIVATE PkgConfig::CCD)
