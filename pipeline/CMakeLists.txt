# pipeline: the only part of surfcap that reads and writes files (and the only user of assimp and PCL).
#   io/       validation, readers, the isolated parser and the reader modules, writers of each format
#   outputs/  what a run writes: maps, glyphs, pictures, the table, the summary (uses io/)
#   job/      options, configuration and the job's stages (uses io/ and outputs/)
#   parallel/ `mpirun ... surfcap place`: the search's tasks over MPI ranks (MPI when CMake finds it)
#   bench/    the benchmark harness behind `surfcap bench` (its own library, not in the job's)
find_package(nlohmann_json 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)  # ROS joint_limits.yaml (io/joint_limits_yaml.cc)

add_library(surfcap_pipeline
  io/file_io.cc
  io/fork_with_pipe.cc
  io/input_validation.cc
  io/isolated_parse.cc
  io/json.cc
  io/json_format.cc
  io/joint_limits_yaml.cc
  io/load_surface.cc
  io/load_urdf.cc
  io/urdf_collision.cc
  io/parallel_writer.cc
  io/path_csv.cc
  io/streamed_cloud_ply.cc
  io/text_precision.cc
  io/cam_path.cc
  io/ply_header.cc
  io/ply_reader.cc
  io/ply_writer.cc
  io/reader_modules.cc
  io/stl_reader.cc
  io/stl_writer.cc
  io/cad_writer.cc
  outputs/colormap.cc
  outputs/figure.cc
  outputs/glyphs.cc
  outputs/html_report.cc
  outputs/map_picture.cc
  outputs/map_statistics.cc
  outputs/path_outputs.cc
  outputs/robot_programs.cc outputs/program_moves.cc outputs/krl_program.cc outputs/rapid_program.cc outputs/ur_move_program.cc
  outputs/placement_picture.cc
  outputs/point_table.cc
  outputs/robot_maps.cc
  outputs/robot_report.cc
  outputs/scalar_map.cc
  outputs/summary.cc
  outputs/surface_maps.cc
  outputs/top_view.cc
  job/analysis_job.cc
  job/config.cc
  job/config_json.cc
  job/curvature_error_job.cc
  job/job_options.cc
  job/job_stages.cc
  job/memory_budget.cc
  job/place_job.cc
  job/path_job.cc
  job/path_surface.cc
  job/path_collisions_job.cc
  job/path_summary.cc
  parallel/mpi_tasks.cc
)
target_include_directories(surfcap_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(surfcap_pipeline PRIVATE SURFCAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(surfcap_pipeline PUBLIC surfcap_geometry surfcap_kinematics TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE urdfdom::urdfdom_model yaml-cpp PkgConfig::CAIRO ${CMAKE_DL_LIBS})

if(MPI_C_FOUND)
  target_compile_definitions(surfcap_pipeline PRIVATE SURFCAP_HAVE_MPI=1)
  target_link_libraries(surfcap_pipeline PRIVATE MPI::MPI_C)
endif()

# The benchmark harness: `surfcap bench` and its timed runs (each a new surfcap process).
add_library(surfcap_bench bench/benchmark.cc)
target_link_libraries(surfcap_bench PUBLIC surfcap_pipeline PRIVATE nlohmann_json::nlohmann_json)

# The assimp, PCL and OpenCASCADE readers are modules that surfcap opens only when a file needs them
# (io/reader_modules.h), built next to the surfcap program; the build tree's copy is the fallback
# for programs elsewhere (the tests).
set(SURFCAP_MODULE_DIR ${PROJECT_BINARY_DIR}/tools)
target_compile_definitions(surfcap_pipeline PRIVATE SURFCAP_MODULE_DIR="${SURFCAP_MODULE_DIR}")
add_library(surfcap_assimp_reader MODULE io/load_mesh_assimp.cc)
target_link_libraries(surfcap_assimp_reader PRIVATE assimp::assimp Eigen3::Eigen)
add_library(surfcap_pcl_reader MODULE io/load_cloud_pcl.cc)
target_link_libraries(surfcap_pcl_reader PRIVATE ${PCL_LIBRARIES} Eigen3::Eigen)
target_include_directories(surfcap_pcl_reader SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
add_library(surfcap_occt_reader MODULE io/load_cad_occt.cc io/write_cad_occt.cc)
target_link_libraries(surfcap_occt_reader PRIVATE TKSTEP TKIGES TKXSBase TKMesh TKBO TKPrim TKTopAlgo TKGeomAlgo TKBRep TKG3d
  TKGeomBase TKMath TKernel Eigen3::Eigen)
target_include_directories(surfcap_occt_reader SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
foreach(module surfcap_assimp_reader surfcap_pcl_reader surfcap_occt_reader)
  target_include_directories(${module} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${module} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SURFCAP_MODULE_DIR})
  add_dependencies(surfcap_pipeline ${module})
endforeach()
