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

# Skip MUMPS 5.5's size-of-a-save-file computation on every factorisation and solve (see
# solver.cpp): only where the library has the routine, called through its PLT.
option(CORVID_MUMPS_SKIP_SAVE_SIZE "Skip MUMPS' save-file size computation on every call" ON)
if(CORVID_MUMPS_SKIP_SAVE_SIZE)
  include(CheckLibraryExists)
  check_library_exists(dmumps_seq __dmumps_save_restore_MOD_dmumps_compute_memory_save ""
                       CORVID_HAVE_MUMPS_SAVE_SIZE)
  if(CORVID_HAVE_MUMPS_SAVE_SIZE)
    target_compile_definitions(corvid_optim PUBLIC CORVID_MUMPS_SKIP_SAVE_SIZE)
    # The executable must export the definition for libdmumps (a dependency of libipopt,
    # not of ours) to bind to it.
    target_link_options(corvid_optim INTERFACE
                        "LINKER:--export-dynamic-symbol=__dmumps_save_restore_MOD_dmumps_compute_memory_save")
  endif()
endif()
