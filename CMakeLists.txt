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
option(SURFCAP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SURFCAP_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
if(SURFCAP_SANITIZE OR SURFCAP_FUZZ)
  # -g1: line tables, enough for the sanitizers' stack traces (file:line); full -g made the sanitized
  # build 28 % slower to compile (a CGAL unit 57 s against 41 s) and its objects 4x larger.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SURFCAP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
option(SURFCAP_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)

# Every dependency is a Debian package (see tools/setup.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)  # CGAL::TBB_support: the kd-trees are built in parallel (Kd_tree::build<Parallel_tag>)
find_package(assimp REQUIRED)
# MPI: `mpirun -np N surfcap place` (pipeline/parallel/mpi_tasks.h); optional. PCL 1.13's config loads
# VTK 9, whose targets name MPI::MPI_C (Debian): find MPI first.
find_package(MPI COMPONENTS C QUIET)
find_program(SURFCAP_MPIRUN NAMES mpirun mpiexec)
if(NOT MPI_C_FOUND OR NOT SURFCAP_MPIRUN)
  set(SURFCAP_MPIRUN "")  # the MPI test skips
endif()
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # the pictures (pipeline/outputs/figure.cc)
find_package(NLopt REQUIRED)  # the placement search (kinematics/placement/placement_search.cc)
# OpenCASCADE (CAD input): only the reader module links it (pipeline/io/load_cad_occt.cc), and the
# CAD tests. No components: Debian's OpenCASCADEConfig.cmake then fails on its DataExchange targets, which
# name Visualization's.
find_package(OpenCASCADE REQUIRED)
find_package(fcl 0.7 REQUIRED)  # collision checking (kinematics/collision/collision_check.cc)

# geometry/ and kinematics/ are one library per folder, a layer. A layer links PUBLIC the layers it
# USES (and so everything below them) and nothing else of surfcap's; heavy dependencies stay PRIVATE
# to the one folder that needs them. The layers and what each may use are written to layers.txt in
# the build folder, against which tests/layers_test.cc holds every #include of the two folders.
# surfcap_layer(TOP LAYER SOURCES stem... [USES layer...] [PUBLIC_LIBS ...] [PRIVATE_LIBS ...]) makes the
# library surfcap_TOP_LAYER of TOP/LAYER/stem.cc, linking PUBLIC the layers of TOP it USES.
function(surfcap_layer top layer)
  cmake_parse_arguments(L "" "" "SOURCES;USES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target surfcap_${top}_${layer})
  set(sources)
  foreach(stem ${L_SOURCES})
    list(APPEND sources ${layer}/${stem}.cc)
  endforeach()
  set(uses)
  foreach(used ${L_USES})
    list(APPEND uses surfcap_${top}_${used})
  endforeach()
  add_library(${target} ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${uses} ${L_PUBLIC_LIBS} PRIVATE ${L_PRIVATE_LIBS})
  list(JOIN uses " " uses_text)
  set_property(GLOBAL APPEND PROPERTY SURFCAP_LAYERS "${target} ${top}/${layer} ${uses_text}")
endfunction()

add_subdirectory(kinematics)
add_subdirectory(geometry)
get_property(surfcap_layers GLOBAL PROPERTY SURFCAP_LAYERS)
list(JOIN surfcap_layers "\n" surfcap_layers_text)
file(WRITE ${PROJECT_BINARY_DIR}/layers.txt "# target folder uses...\n${surfcap_layers_text}\n")
add_subdirectory(pipeline)
add_subdirectory(tools)

if(SURFCAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(SURFCAP_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
