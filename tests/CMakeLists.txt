include(GoogleTest)

# One test executable per library keeps link time low; each file tests one algorithm. The tests of
# geometry/ and kinematics/ mirror their folders: one executable per layer, linking only that layer
# (and the reference workpieces of geometry/surface, where a kinematics test places a point of WP1 or
# WP2), so that a test cannot lean on a layer above the one it tests.
# Labels: `ctest -L unit` (seconds, no program runs), `-L end_to_end` (the surfcap program and whole
# jobs), `-L meshlab` (MeshLab reads the outputs).
# surfcap_layer_tests(TOP LAYER TEST... [LINKS extra...]): the executable TOP_LAYER_tests of
# TOP/LAYER/TEST_test.cc, linking surfcap_TOP_LAYER and the extra targets.
function(surfcap_layer_tests top layer)
  cmake_parse_arguments(T "" "" "LINKS" ${ARGN})
  set(sources)
  foreach(test ${T_UNPARSED_ARGUMENTS})
    list(APPEND sources ${top}/${layer}/${test}_test.cc)
  endforeach()
  add_executable(${top}_${layer}_tests ${sources})
  target_link_libraries(${top}_${layer}_tests PRIVATE surfcap_${top}_${layer} ${T_LINKS} GTest::gtest_main)
  gtest_discover_tests(${top}_${layer}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# test_chains.h compares the chains with the built-in arms; the reference workpieces place the points.
surfcap_layer_tests(kinematics chain opw_kinematics opw_detection numerical_inverse_kinematics
  LINKS surfcap_kinematics_arms)
surfcap_layer_tests(kinematics arms forward_kinematics inverse_kinematics workspace_reach
  controller_configuration)
surfcap_layer_tests(kinematics method surface_point_kinematics constrained_jacobian capability
  smallest_singular_value first_principles ellipse_verification LINKS surfcap_geometry_surface)
surfcap_layer_tests(kinematics placement part_placement placement_search placement_grid
  LINKS surfcap_geometry_surface)
surfcap_layer_tests(kinematics planning branch_choice path_feed best_tool_roll time_optimal_path joint_move
  timed_path
  LINKS surfcap_geometry_surface)
surfcap_layer_tests(kinematics collision arm_capsules collision_check path_collisions)
surfcap_layer_tests(geometry surface surface_frame workpiece item_share)
surfcap_layer_tests(geometry mesh mesh_sheets weld_vertices median_spacing)
surfcap_layer_tests(geometry fit jet_fit native_jet_fit determined_jet_fit small_least_squares chord_curvature two_lines
  primitive_surface primitive_detection)
surfcap_layer_tests(geometry cad cad_faces cad_seams)
surfcap_layer_tests(geometry analysis surface_analysis scale_selection curvature_agreement tiled_analysis)
surfcap_layer_tests(geometry paths surface_path approach_direction blended_frame chord_refinement)

# The layers: every #include of geometry/ and kinematics/ against what its folder's library links
# (layers.txt, written by the top-level CMakeLists.txt), and the house rules on file and function size.
add_executable(layers_tests layers_test.cc)
target_link_libraries(layers_tests PRIVATE GTest::gtest_main)
target_compile_definitions(layers_tests PRIVATE SURFCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SURFCAP_LAYERS_FILE="${PROJECT_BINARY_DIR}/layers.txt")
gtest_discover_tests(layers_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(pipeline_tests
  pipeline/load_surface_test.cc
  pipeline/ply_writer_test.cc
  pipeline/file_io_test.cc
  pipeline/config_test.cc
  pipeline/load_urdf_test.cc
  pipeline/json_test.cc
  pipeline/isolated_parse_test.cc
  pipeline/reader_modules_test.cc
  pipeline/hard_inputs_test.cc
  pipeline/fuzz_regression_test.cc
  pipeline/figure_test.cc
  pipeline/html_report_test.cc
  pipeline/path_csv_test.cc
  pipeline/text_precision_test.cc
  pipeline/ply_reader_test.cc
  pipeline/joint_limits_yaml_test.cc
  pipeline/cam_path_test.cc
  pipeline/memory_budget_test.cc
)
target_link_libraries(pipeline_tests PRIVATE surfcap_pipeline GTest::gtest_main PkgConfig::CAIRO)
target_compile_definitions(pipeline_tests PRIVATE SURFCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(pipeline_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The surfcap program and whole jobs, end to end, and the outputs against recorded hashes.
add_executable(end_to_end_tests
  pipeline/analysis_job_test.cc
  pipeline/cli_test.cc
  pipeline/controller_programs_test.cc
  pipeline/path_collisions_test.cc
  pipeline/workpiece_cloud_test.cc
  pipeline/golden_outputs_test.cc
  pipeline/report_test.cc
  pipeline/mpi_jobs_test.cc
  pipeline/tiled_jobs_test.cc
)
# MeshLab reading every output (needs meshlabserver and xvfb-run).
add_executable(meshlab_tests pipeline/meshlab_test.cc)
target_compile_definitions(end_to_end_tests PRIVATE SURFCAP_MPIRUN="${SURFCAP_MPIRUN}"
  $<$<BOOL:${MPI_C_FOUND}>:SURFCAP_HAVE_MPI=1>)
find_package(yaml-cpp REQUIRED)
target_link_libraries(end_to_end_tests PRIVATE yaml-cpp)  # reads the ROS trajectory back
foreach(target end_to_end_tests meshlab_tests)
  target_link_libraries(${target} PRIVATE surfcap_pipeline GTest::gtest_main PkgConfig::CAIRO)
  target_compile_definitions(${target} PRIVATE SURFCAP_BINARY="$<TARGET_FILE:surfcap>"
    SURFCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${target} surfcap)
endforeach()
gtest_discover_tests(end_to_end_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS end_to_end)
gtest_discover_tests(meshlab_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS meshlab)

# CAD input through OpenCASCADE: primitives built and written by the test, read back by surfcap.
add_executable(cad_tests cad/cad_input_test.cc cad/cad_export_test.cc cad/export_judge.cc cad/real_parts_test.cc cad/coarse_primitives_test.cc cad/parametrisation_test.cc cad/cad_path_test.cc cad/test_shapes.cc)
target_link_libraries(cad_tests PRIVATE surfcap_pipeline GTest::gtest_main TKSTEP TKIGES TKXSBase TKPrim TKFillet TKBO TKTopAlgo TKBRep
  TKG3d TKMath TKernel)
target_include_directories(cad_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(cad_tests PRIVATE SURFCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SURFCAP_BINARY="$<TARGET_FILE:surfcap>")
add_dependencies(cad_tests surfcap_occt_reader surfcap)
# COST: ctest -j starts the CAD tests first (a fresh build has no timings): the real parts take 1-2 min
# each under the sanitizers, and started last they would run alone at the end.
gtest_discover_tests(cad_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS end_to_end COST 100)
# Under the sanitizers the real parts are judged at one tessellation (the figures are the Release run's;
# the sanitizers look at the same code on fewer vertices: CrankArm's nine exports took 223 s there).
# The bench's end-to-end test runs one round there, not two (CGAL's RANSAC, whose cost does not fall with
# the part's size, made it the sanitized run's longest test, 95 s).
if(SURFCAP_SANITIZE)
  target_compile_definitions(cad_tests PRIVATE SURFCAP_SANITIZED=1)
  target_compile_definitions(end_to_end_tests PRIVATE SURFCAP_SANITIZED=1)
endif()

# Benchmarks (Google Benchmark): built, never run by ctest.
if(SURFCAP_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(kinematics_benchmark benchmarks/kinematics_benchmark.cc)
    target_link_libraries(kinematics_benchmark PRIVATE surfcap_kinematics surfcap_geometry_surface benchmark::benchmark)
    add_executable(collision_benchmark benchmarks/collision_benchmark.cc)
    target_link_libraries(collision_benchmark PRIVATE surfcap_kinematics surfcap_geometry_surface benchmark::benchmark)
    add_executable(jet_fit_benchmark benchmarks/jet_fit_benchmark.cc)
    target_link_libraries(jet_fit_benchmark PRIVATE surfcap_geometry benchmark::benchmark)
    add_executable(mesh_setup_benchmark benchmarks/mesh_setup_benchmark.cc)
    target_link_libraries(mesh_setup_benchmark PRIVATE surfcap_geometry benchmark::benchmark)
    add_executable(reader_benchmark benchmarks/reader_benchmark.cc)
    target_link_libraries(reader_benchmark PRIVATE surfcap_pipeline benchmark::benchmark)
    add_executable(picture_benchmark benchmarks/picture_benchmark.cc)
    target_link_libraries(picture_benchmark PRIVATE surfcap_pipeline benchmark::benchmark)
  endif()
endif()
