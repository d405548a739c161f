cmake_minimum_required(VERSION 3.20)
project(corvid VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CORVID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CORVID_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(CORVID_BUILD_TESTS "Build the test suite" ON)
option(CORVID_BUILD_BENCHMARKS "Build Google Benchmark executables" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CORVID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Include roots: the repository (translators/..., planners/...) and src/ (common/..., geometry/...).
include_directories(${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
set(CORVID_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(CORVID_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared CACHE PATH "The shared folder with IPC sample tasks")

find_package(Threads REQUIRED)

if(CORVID_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# Each module folder brings its own CMakeLists.txt; the order is the dependency order.
foreach(dir src/common translators planners src/geometry src/collision src/io src/optim src/pathopt src/lgp src/viewer src/cli tests scripts)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
