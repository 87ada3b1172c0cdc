include(GoogleTest)

# One test executable per library keeps link time low; each file tests one algorithm.
# Labels: `ctest -L unit` (seconds, no program runs), `-L end_to_end` (the surfcap program and whole
# jobs), `-L meshlab` (MeshLab reads the outputs).
add_executable(kinematics_tests
  kinematics/forward_kinematics_test.cc
  kinematics/inverse_kinematics_test.cc
  kinematics/surface_point_kinematics_test.cc
  kinematics/opw_kinematics_test.cc
  kinematics/opw_detection_test.cc
  kinematics/numerical_inverse_kinematics_test.cc
  kinematics/constrained_jacobian_test.cc
  kinematics/capability_test.cc
  kinematics/smallest_singular_value_test.cc
  kinematics/first_principles_test.cc
  kinematics/ellipse_verification_test.cc
  kinematics/branch_choice_test.cc
  kinematics/part_placement_test.cc
  kinematics/workspace_reach_test.cc
  kinematics/placement_search_test.cc
  kinematics/placement_grid_test.cc
  kinematics/path_feed_test.cc
  kinematics/best_tool_roll_test.cc
)
target_link_libraries(kinematics_tests PRIVATE surfcap_kinematics surfcap_geometry GTest::gtest_main)
gtest_discover_tests(kinematics_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(geometry_tests
  geometry/surface_frame_test.cc
  geometry/workpiece_test.cc
  geometry/jet_fit_test.cc
  geometry/native_jet_fit_test.cc
  geometry/scale_selection_test.cc
  geometry/determined_jet_fit_test.cc
  geometry/small_least_squares_test.cc
  geometry/mesh_sheets_test.cc
  geometry/weld_vertices_test.cc
  geometry/surface_analysis_test.cc
  geometry/curvature_agreement_test.cc
  geometry/cad_faces_test.cc
  geometry/approach_direction_test.cc
  geometry/cad_seams_test.cc
  geometry/surface_path_test.cc
)
target_link_libraries(geometry_tests PRIVATE surfcap_geometry GTest::gtest_main)
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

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
    target_link_libraries(kinematics_benchmark PRIVATE surfcap_kinematics surfcap_geometry benchmark::benchmark)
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
