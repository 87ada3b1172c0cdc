# pipeline: the only part of surfcap that reads and writes files (and the only user of assimp and PCL).
add_library(surfcap_pipeline
  file_io.cc
  huge_pages.cc
  input_validation.cc
  load_surface.cc
  stl_reader.cc
  isolated_parse.cc
  load_mesh_assimp.cc
  load_cloud_pcl.cc
  colormap.cc
  ply_writer.cc
  stl_writer.cc
  glyphs.cc
  analysis_job.cc
  robot_report.cc
  json.cc
  png_writer.cc
  top_view.cc
  benchmark.cc
  config.cc
)
target_include_directories(surfcap_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(surfcap_pipeline PRIVATE SURFCAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(surfcap_pipeline PUBLIC surfcap_geometry surfcap_kinematics TBB::tbb
  PRIVATE assimp::assimp ZLIB::ZLIB ${PCL_LIBRARIES})
target_include_directories(surfcap_pipeline SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
