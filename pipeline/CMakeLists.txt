# pipeline: the only part of surfcap that reads and writes files (and the only user of assimp and PCL).
add_library(surfcap_pipeline
  file_io.cc
  huge_pages.cc
  input_validation.cc
  load_surface.cc
  stl_reader.cc
  isolated_parse.cc
  reader_modules.cc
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
  PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS})

# The assimp and PCL readers are modules that surfcap opens only when a file needs them
# (reader_modules.h), built next to the surfcap program; the build tree's copy is the fallback
# for programs elsewhere (the tests).
set(SURFCAP_MODULE_DIR ${PROJECT_BINARY_DIR}/tools)
target_compile_definitions(surfcap_pipeline PRIVATE SURFCAP_MODULE_DIR="${SURFCAP_MODULE_DIR}")
add_library(surfcap_assimp_reader MODULE load_mesh_assimp.cc)
target_link_libraries(surfcap_assimp_reader PRIVATE assimp::assimp Eigen3::Eigen)
add_library(surfcap_pcl_reader MODULE load_cloud_pcl.cc)
target_link_libraries(surfcap_pcl_reader PRIVATE ${PCL_LIBRARIES} Eigen3::Eigen)
target_include_directories(surfcap_pcl_reader SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
foreach(module surfcap_assimp_reader surfcap_pcl_reader)
  target_include_directories(${module} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${module} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SURFCAP_MODULE_DIR})
  add_dependencies(surfcap_pipeline ${module})
endforeach()
