// The outputs of Phase B: NAME_velocity.ply (the paper's velocity capability, Fig. 10), NAME_feed.ply
// (the feed safe in every direction under the joint speed limits), NAME_velocity_ellipses.ply (the
// ellipses of J_C#, Figs. 8-9), NAME_verification.ply (the vectors of eq. 68, Fig. 11) and their PNGs.
#pragma once

#include <string>

#include "geometry/surface/parallel_touch_allocator.h"
#include "kinematics/method/surface_point_kinematics.h"
#include "pipeline/io/parallel_writer.h"
#include "pipeline/outputs/html_report.h"
#include "pipeline/outputs/top_view.h"
#include "pipeline/outputs/scalar_map.h"

namespace surfcap {

struct RobotMapSources {
  const ParallelTouchVector<PointKinematics>& points;  ///< One per sample; status as reported.
  Eigen::Isometry3d base_from_part;
  std::string robot_name;
  std::string branch;  ///< How the IK branch was chosen, for the pictures' titles: "right-up-noflip", ...
};

struct RobotMaps {
  Stats capability_m_s, minor_m_s, major_m_s, feed_min_m_s, feed_max_m_s, sigma_min_J;  ///< Over ok points.
  double velocity_scale = 0;             ///< Metres of ellipse per (m/s per rad/s) (as used).
  double worst_verification_misfit = 0;  ///< Largest eq. 68 misfit over the drawn ellipses (VerifyEllipse).
  /// With sources.report_pictures: the velocity and feed pictures (when sources.write_png) and their
  /// histograms.
  std::vector<ReportPicture> pictures;
};

/// Builds and writes the robot maps through `writer`, in `spare_meshes` (storage reused); returns when
/// they are written. The pictures shade `view` (the surface maps' rasterisation; null: no pictures).
RobotMaps WriteRobotMaps(ParallelWriter& writer, const MapSources& sources, const RobotMapSources& robot,
                         const GlyphLayout& layout, const std::string& prefix, PlyMesh (&spare_meshes)[2],
                         const SurfaceView* view);

}  // namespace surfcap
