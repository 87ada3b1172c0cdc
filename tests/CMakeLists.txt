include(GoogleTest)

# One test executable per library keeps link time low; each file tests one algorithm. The tests of
# geometry/ and kinematics/ mirror their folders: one executable per layer, linking only that layer
# (and the reference workpieces of geometry/surface, where a kinematics test places a point of WP1 or
# WP2), so that a test cannot lean on a layer above the one it tests.
# Labels: `ctest -L unit` (seconds, no program runs), `-L end_to_end` (the surfcap program and whole
# jobs), `-L meshlab` (MeshLab reads the outputs).
function(surfcap_layer_tests name)
  cmake_parse_arguments(T "" "" "SOURCES;LINKS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LINKS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

surfcap_layer_tests(kinematics_chain_tests
  SOURCES kinematics/chain/opw_kinematics_test.cc kinematics/chain/opw_detection_test.cc
    kinematics/chain/numerical_inverse_kinematics_test.cc
  LINKS surfcap_kinematics_chain surfcap_kinematics_arms)  # test_chains.h compares with the built-in arms
surfcap_layer_tests(kinematics_arms_tests
  SOURCES kinematics/arms/forward_kinematics_test.cc kinematics/arms/inverse_kinematics_test.cc
    kinematics/arms/workspace_reach_test.cc
  LINKS surfcap_kinematics_arms)
surfcap_layer_tests(kinematics_method_tests
  SOURCES kinematics/method/surface_point_kinematics_test.cc kinematics/method/constrained_jacobian_test.cc
    kinematics/method/capability_test.cc kinematics/method/smallest_singular_value_test.cc
    kinematics/method/first_principles_test.cc kinematics/method/ellipse_verification_test.cc
  LINKS surfcap_kinematics_method surfcap_geometry_surface)
surfcap_layer_tests(kinematics_placement_tests
  SOURCES kinematics/placement/part_placement_test.cc kinematics/placement/placement_search_test.cc
    kinematics/placement/placement_grid_test.cc
  LINKS surfcap_kinematics_placement surfcap_geometry_surface)
surfcap_layer_tests(kinematics_planning_tests
  SOURCES kinematics/planning/branch_choice_test.cc kinematics/planning/path_feed_test.cc
    kinematics/planning/best_tool_roll_test.cc
  LINKS surfcap_kinematics_planning surfcap_geometry_surface)

surfcap_layer_tests(geometry_surface_tests
  SOURCES geometry/surface/surface_frame_test.cc geometry/surface/workpiece_test.cc
  LINKS surfcap_geometry_surface)
surfcap_layer_tests(geometry_mesh_tests
  SOURCES geometry/mesh/mesh_sheets_test.cc geometry/mesh/weld_vertices_test.cc
  LINKS surfcap_geometry_mesh)
surfcap_layer_tests(geometry_fit_tests
  SOURCES geometry/fit/jet_fit_test.cc geometry/fit/native_jet_fit_test.cc geometry/fit/determined_jet_fit_test.cc
    geometry/fit/small_least_squares_test.cc
  LINKS surfcap_geometry_fit)
surfcap_layer_tests(geometry_cad_tests
  SOURCES geometry/cad/cad_faces_test.cc geometry/cad/cad_seams_test.cc
  LINKS surfcap_geometry_cad)
surfcap_layer_tests(geometry_analysis_tests
  SOURCES geometry/analysis/surface_analysis_test.cc geometry/analysis/scale_selection_test.cc
    geometry/analysis/curvature_agreement_test.cc
  LINKS surfcap_geometry_analysis)
surfcap_layer_tests(geometry_paths_tests
  SOURCES geometry/paths/surface_path_test.cc geometry/paths/approach_direction_test.cc
  LINKS surfcap_geometry_paths)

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
  pipeline/ply_reader_test.cc
)
target_link_libraries(pipeline_tests PRIVATE surfcap_pipeline GTest::gtest_main PkgConfig::CAIRO)
target_compile_definitions(pipeline_tests PRIVATE SURFCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(pipeline_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The surfcap program and whole jobs, end to end, and the outputs against recorded hashes.
add_executable(end_to_end_tests
  pipeline/analysis_job_test.cc
  pipeline/cli_test.cc
  pipeline/golden_outputs_test.cc
  pipeline/report_test.cc
  pipeline/mpi_place_test.cc
)
# MeshLab reading every output (needs meshlabserver and xvfb-run).
add_executable(meshlab_tests pipeline/meshlab_test.cc)
target_compile_definitions(end_to_end_tests PRIVATE SURFCAP_MPIRUN="${SURFCAP_MPIRUN}"
  $<$<BOOL:${MPI_C_FOUND}>:SURFCAP_HAVE_MPI=1>)
foreach(target end_to_end_tests meshlab_tests)
  target_link_libraries(${target} PRIVATE surfcap_pipeline GTest::gtest_main PkgConfig::CAIRO)
  target_compile_definitions(${target} PRIVATE SURFCAP_BINARY="$<TARGET_FILE:surfcap>"
    SURFCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${target} surfcap)
endforeach()
gtest_discover_tests(end_to_end_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS end_to_end)
gtest_discover_tests(meshlab_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS meshlab)

# CAD input through OpenCASCADE: primitives built and written by the test, read back by surfcap.
add_executable(cad_tests cad/cad_input_test.cc cad/cad_export_test.cc cad/parametrisation_test.cc cad/test_shapes.cc)
target_link_libraries(cad_tests PRIVATE surfcap_pipeline GTest::gtest_main TKSTEP TKIGES TKXSBase TKPrim TKFillet TKBO TKTopAlgo TKBRep
  TKG3d TKMath TKernel)
target_include_directories(cad_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(cad_tests PRIVATE SURFCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cad_tests surfcap_occt_reader)
gtest_discover_tests(cad_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS end_to_end)

# Benchmarks (Google Benchmark): built, never run by ctest.
if(SURFCAP_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(kinematics_benchmark benchmarks/kinematics_benchmark.cc)
    target_link_libraries(kinematics_benchmark PRIVATE surfcap_kinematics surfcap_geometry_surface benchmark::benchmark)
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
