find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(corvid_optim problem.cpp solver.cpp ipopt_adapter.cpp finite_difference.cpp)
target_include_directories(corvid_optim PUBLIC ${CORVID_SOURCE_DIR}/src)
target_link_libraries(corvid_optim PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT)

# Replace Ipopt's getrusage-based task timers by a monotonic clock (see solver.cpp).
option(CORVID_IPOPT_MONOTONIC_TIMERS "Time Ipopt's sub-tasks with a monotonic clock instead of getrusage" ON)
if(CORVID_IPOPT_MONOTONIC_TIMERS)
  target_compile_definitions(corvid_optim PRIVATE CORVID_IPOPT_MONOTONIC_TIMERS)
endif()
