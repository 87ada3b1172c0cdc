# geometry: surfaces, neighbourhoods and the jet fit (Phase A). Knows nothing of files.
# Layers, bottom to top (each folder a library that links only the layers below it that it uses):
#   surface/   the per-point types (SurfaceSamples, SurfaceFrame), the reference workpieces, small utilities
#   mesh/      welding, mesh sheets and rings, the kd-tree neighbour search (CGAL)          uses surface
#   fit/       the jet fits (CGAL, native, determined), least squares, fit checks (CGAL)   uses surface
#   cad/       a CAD model's faces and smooth seams                                        uses surface
#   analysis/  Phase A as a stage: neighbourhoods, per-point fits, scale selection, noise  uses surface mesh fit
#   paths/     tool paths on the analysed surface, the approach direction                  uses surface mesh
surfcap_layer(surfcap_geometry_surface geometry/surface
  SOURCES surface/surface_frame.cc surface/workpiece.cc
  PUBLIC_LIBS Eigen3::Eigen TBB::tbb)
surfcap_layer(surfcap_geometry_mesh geometry/mesh
  SOURCES mesh/weld_vertices.cc mesh/mesh_sheets.cc mesh/point_neighbours.cc
  USES surfcap_geometry_surface
  PRIVATE_LIBS CGAL::CGAL CGAL::TBB_support)
surfcap_layer(surfcap_geometry_fit geometry/fit
  SOURCES fit/jet_fit.cc fit/small_least_squares.cc fit/native_jet_fit.cc fit/determined_jet_fit.cc
    fit/neighbourhood_check.cc fit/fit_plausibility.cc
  USES surfcap_geometry_surface
  PRIVATE_LIBS CGAL::CGAL)
surfcap_layer(surfcap_geometry_cad geometry/cad
  SOURCES cad/cad_faces.cc cad/cad_seams.cc
  USES surfcap_geometry_surface)
surfcap_layer(surfcap_geometry_analysis geometry/analysis
  SOURCES analysis/surface_analysis.cc analysis/surface_analysis_patches.cc analysis/surface_analysis_point_fit.cc
    analysis/surface_analysis_exact.cc analysis/surface_analysis_scale.cc analysis/surface_analysis_noise.cc
    analysis/scale_selection.cc analysis/curvature_agreement.cc
  USES surfcap_geometry_surface surfcap_geometry_mesh surfcap_geometry_fit)
surfcap_layer(surfcap_geometry_paths geometry/paths
  SOURCES paths/surface_path.cc paths/approach_direction.cc paths/blended_frame.cc
  USES surfcap_geometry_surface surfcap_geometry_mesh)

# The whole of geometry/ for its users (pipeline/).
add_library(surfcap_geometry INTERFACE)
target_link_libraries(surfcap_geometry INTERFACE surfcap_geometry_surface surfcap_geometry_mesh surfcap_geometry_fit
  surfcap_geometry_cad surfcap_geometry_analysis surfcap_geometry_paths)
