cmake_minimum_required(VERSION 3.20)
project(surfcap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

option(SURFCAP_TESTS "Build the tests" ON)
option(SURFCAP_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)

# Every dependency is a Debian package (see tools/setup.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
# PCL 1.13's config loads VTK 9, whose targets name MPI::MPI_C (Debian): find MPI first.
find_package(MPI COMPONENTS C QUIET)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)

add_subdirectory(kinematics)
add_subdirectory(geometry)
add_subdirectory(pipeline)
add_subdirectory(tools)

if(SURFCAP_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
