# corvid_io: scene files (YAML + URDF robots). Result writers may join later.
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
add_library(corvid_io scene_loader.cpp urdf_import.cpp)
target_link_libraries(corvid_io PUBLIC corvid_geometry corvid_common PRIVATE yaml-cpp PkgConfig::URDFDOM)
