// Tool paths on the analysed surface (part frame, m): a user's path snapped onto it, or a zig-zag
// raster laid over it. A path point is a position on the tangent plane of its nearest analysed sample,
// with that sample's frame (normal, curvature): the jet's first-order surface there.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace surfcap {

/// The analysed points a path may use (those whose status is ok), part frame, m.
struct PathSurface {
  std::vector<Eigen::Vector3d> positions_m, normals;
  std::vector<int> sample;  ///< Each one's index among the job's samples.
  double spacing_m = 0;     ///< Typical distance between neighbours (the median spacing).
};

struct PathPoint {
  Eigen::Vector3d position_m;  ///< On the tangent plane of `nearest`, part frame.
  int nearest = -1;            ///< Index into PathSurface (not the sample index).
  bool gap_before = false;     ///< The path leaves the surface between the previous point and this one.
};

/// Nearest analysed point to each query, from a uniform grid of cells (a spatial hash): exact.
class NearestSurfacePoint {
 public:
  /// `planar`: distances in the x-y plane only (a raster seen from above); else in 3D.
  NearestSurfacePoint(const std::vector<Eigen::Vector3d>& positions_m, double cell_m, bool planar);
  /// The index of the nearest point within `max_distance_m` of `query`, if any.
  std::optional<int> Find(const Eigen::Vector3d& query, double max_distance_m) const;
  /// Every point within `radius_m` of `query`, in index order.
  std::vector<int> AllWithin(const Eigen::Vector3d& query, double radius_m) const;

 private:
  // Calls visit(index, squared distance) for each point in the cells within `reach_m` of q.
  template <typename Visit>
  void ForEachNear(const Eigen::Vector3d& q, double reach_m, Visit visit) const;
  long long Key(long long ix, long long iy, long long iz) const;
  const std::vector<Eigen::Vector3d>& positions_;
  double cell_;
  bool planar_;
  std::vector<long long> keys_;  // sorted cell keys of the points
  std::vector<int> order_;       // the points' indices in key order
};

struct SnapOptions {
  double max_normal_distance_m = 5e-4;  ///< From the nearest point's tangent plane.
  double max_lateral_spacings = 3;      ///< Along it, in spacings: farther is off the analysed surface.
};

/// Each of `points_m` (part frame) on the tangent plane of its nearest analysed point. Throws
/// std::invalid_argument("line N: ...") for the first point farther than the options allow, or not
/// finite; N is lines[i] (the file's line), or i + 1 where `lines` is empty.
std::vector<PathPoint> SnapPathToSurface(const PathSurface& surface, const std::vector<Eigen::Vector3d>& points_m,
                                         const SnapOptions& options, const std::vector<int>& lines = {});

struct RasterOptions {
  /// The raster is laid out on the plane normal to this (part frame; the tool's side), seen from it:
  /// with the default, the part's x-y plane seen from above.
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();
  /// Direction of the lines on that plane, from its x axis (the part's x projected on it, or y where x
  /// is the approach) towards its y axis (approach x x-axis); for the default, from x towards y.
  double angle_rad = 0;
  double step_m = 0.01;  ///< Distance between lines.
  double point_spacing_m = 0;  ///< Along a line; 0: the surface's spacing.
};

/// A zig-zag over the part seen from the approach side: lines at `angle_rad`, `step_m` apart, walked
/// alternately forwards and backwards, each point moved along the approach onto the tangent plane of
/// the analysed point nearest it as seen from there. Where a line leaves the surface (no analysed point
/// within 1.5 point spacings) the next point on the surface gets gap_before.
std::vector<PathPoint> RasterPath(const PathSurface& surface, const RasterOptions& options);

}  // namespace surfcap
