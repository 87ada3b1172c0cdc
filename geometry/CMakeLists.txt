# geometry: surfaces, neighbourhoods and the jet fit (Phase A). Knows nothing of files.
# Layers, bottom to top (each folder a library that links only the layers below it that it uses):
#   surface/   the per-point types (SurfaceSamples, SurfaceFrame), the reference workpieces, small utilities
#   mesh/      welding, mesh sheets and rings, the kd-tree neighbour search (CGAL)          uses surface
#   fit/       the jet fits (CGAL, native, determined), least squares, fit checks (CGAL)   uses surface
#   cad/       a CAD model's faces and smooth seams                                        uses surface
#   analysis/  Phase A as a stage: neighbourhoods, per-point fits, scale selection, noise  uses surface mesh fit
#   paths/     tool paths on the analysed surface, their frames, the approach direction    uses surface mesh fit
surfcap_layer(geometry surface SOURCES surface_frame workpiece PUBLIC_LIBS Eigen3::Eigen TBB::tbb)
surfcap_layer(geometry mesh SOURCES weld_vertices mesh_sheets point_neighbours median_spacing USES surface
  PRIVATE_LIBS CGAL::CGAL CGAL::TBB_support)
surfcap_layer(geometry fit SOURCES jet_fit small_least_squares native_jet_fit determined_jet_fit chord_curvature two_lines primitive_surface primitive_detection neighbourhood_check
  fit_plausibility USES surface PRIVATE_LIBS CGAL::CGAL)
# CGAL's RANSAC is all of primitive_detection.cc but 40 lines of conversions. Under the sanitizers that
# unit keeps UBSan but not ASan, whose allocator bookkeeping made it 5x slower ('surfcap bench --sizes
# 3000 --repeat 2' 114 s against 76 s, the sanitized suite's CAD tests alike); the code around it
# (primitive_surface.cc, the analysis) stays under both.
if(SURFCAP_SANITIZE)
  set_source_files_properties(fit/primitive_detection.cc PROPERTIES COMPILE_OPTIONS -fno-sanitize=address)
endif()
surfcap_layer(geometry cad SOURCES cad_faces cad_seams USES surface)
surfcap_layer(geometry analysis SOURCES surface_analysis surface_analysis_patches surface_analysis_point_fit
  surface_analysis_exact surface_analysis_scale surface_analysis_noise surface_analysis_coarse surface_analysis_primitives scale_selection curvature_agreement tiled_analysis
  USES surface mesh fit)
surfcap_layer(geometry paths SOURCES surface_path approach_direction blended_frame chord_refinement USES surface mesh fit)

# The whole of geometry/ for its users (pipeline/).
add_library(surfcap_geometry INTERFACE)
target_link_libraries(surfcap_geometry INTERFACE surfcap_geometry_surface surfcap_geometry_mesh surfcap_geometry_fit
  surfcap_geometry_cad surfcap_geometry_analysis surfcap_geometry_paths)
