# geometry: surfaces, neighbourhoods and the jet fit. Knows nothing of files.
add_library(surfcap_geometry
  surface_frame.cc
  weld_vertices.cc
  workpiece.cc
  mesh_sheets.cc
  point_neighbours.cc
  neighbourhood_check.cc
  jet_fit.cc
  small_least_squares.cc
  native_jet_fit.cc
  scale_selection.cc
  determined_jet_fit.cc
  fit_plausibility.cc
  surface_analysis.cc
  surface_path.cc
  curvature_agreement.cc
  cad_faces.cc
  cad_seams.cc
  approach_direction.cc
)
target_include_directories(surfcap_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(surfcap_geometry PUBLIC Eigen3::Eigen TBB::tbb PRIVATE CGAL::CGAL CGAL::TBB_support)
