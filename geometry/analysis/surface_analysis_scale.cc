// Phase A, scale selection and shared jets: pilots spread over the part climb a ladder of growing
// patches (geometry/analysis/scale_selection.h chooses the largest consistent one), every fitted
// vertex takes the median radius of the pilots around it, and one jet per site (a cube and a radius)
// is fitted for all its vertices to read off. Reads the input through the Setup; writes the Setup's
// levels, patch radii and shared jets.

#include "geometry/analysis/surface_analysis_impl.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "geometry/analysis/scale_selection.h"

namespace surfcap::analysis_internal {

namespace {

// One fit of the ladder: the native fit (it reports its noise gain), kept only where the final fit
// would also be ok on it without the determined fit's help.
std::optional<JetFitResult> LadderFit(const Setup& setup, int v, const Eigen::Vector3d& prior_normal,
                                      const std::vector<int>& ids, Scratch& s) {
  const auto t_fit = Clock::now();
  s.points.clear();
  for (int id : ids) s.points.push_back(setup.samples.positions_m[id]);
  JetFitOptions options = setup.fit_options;
  options.fitter = JetFitter::kNative;
  const JetFitResult fit = FitJetNative(s.points, OrientTowards(setup, v, prior_normal), options);
  const bool ok = fit.status == JetFitStatus::kOk && fit.condition <= setup.determined_above_condition &&
                  fit.pca_ratio <= setup.options.max_pca_ratio && fit.mean_curvature_noise_gain > 0 &&
                  FitIsPlausible(setup, v, prior_normal, fit, s);
  s.fit_s += Since(t_fit);
  if (!ok) return std::nullopt;
  return fit;
}

// A fit's residual per degree of freedom: an unbiased estimate of the heights' noise.
double ResidualPerFreedom(const JetFitResult& fit, size_t n, int coefficients) {
  return fit.residual_rms_m * std::sqrt(double(n) / std::max<double>(1, double(n) - coefficients));
}

ScaleEstimate EstimateOf(const JetFitResult& fit, double noise_m) {
  return {0.5 * (fit.k1_per_m + fit.k2_per_m), noise_m * fit.mean_curvature_noise_gain};
}

// One rung of the ladder: its patch radius, fit and residual per degree of freedom.
struct Rung {
  double radius_m;
  JetFitResult fit;
  double noise_m;
};

// The ladder's next fit above the base at pilot v onto `rungs`; false where there is none (too few
// points, or the fit is not ok).
bool AddRung(const Setup& setup, int v, const Eigen::Vector3d& prior_normal, double base_radius,
             std::vector<Rung>& rungs, Scratch& s) {
  const int step = static_cast<int>(rungs.size()) + 1;
  if (step > setup.options.scale.steps) return false;
  const int coefficients = JetCoefficientCount(setup.options.jet_degree);
  const double radius = base_radius * std::pow(2.0, 0.5 * step);
  const std::vector<int> ids = PatchAtRadius(setup, v, radius, setup.options.scale.points_per_fit, s);
  if (static_cast<int>(ids.size()) < 2 * coefficients) return false;
  const std::optional<JetFitResult> fit = LadderFit(setup, v, prior_normal, ids, s);
  if (!fit) return false;
  rungs.push_back({radius, *fit, ResidualPerFreedom(*fit, ids.size(), coefficients)});
  return true;
}

// The heights' noise at a pilot, m, where the climb with the base fit's residual stopped because rung
// `grown`'s residual grew past it: the residual where it levels off above that rung (a rung within
// kSaturatedGrowth of the one below) at no more than kNoiseGrowthCap times the base's, else the base's.
// That plateau is the noise of a scan correlated over about the base patch, which the base jet partly
// follows and so understates (a real scan of a cylinder of R 252 mm read H from -32 to +27 1/m on its
// base patches); its top is taken, the last rung before the residual grows again (noisier points
// further out, or truncation). Truncation alone keeps growing, as r^5 for degree 4 (5.7x per rung),
// and passes the cap on a coarse or curved CAD mesh. 1.6: the residuals of fits on 48 points scatter
// by about 12 %, so neighbouring rungs of a plateau differ by up to 1.4x.
constexpr double kSaturatedGrowth = 1.6, kNoiseGrowthCap = 8;

double PilotNoise(double first_noise_m, const std::vector<Rung>& rungs, size_t grown) {
  auto saturated = [&](size_t i) {
    return rungs[i].noise_m <= kNoiseGrowthCap * first_noise_m &&
           rungs[i].noise_m <= kSaturatedGrowth * rungs[i - 1].noise_m;
  };
  size_t i = grown + 1;
  while (i < rungs.size() && rungs[i].noise_m <= kNoiseGrowthCap * first_noise_m && !saturated(i)) ++i;
  if (i >= rungs.size() || !saturated(i)) return first_noise_m;
  while (i + 1 < rungs.size() && saturated(i + 1)) ++i;  // the top of the plateau
  return std::max(rungs[i].noise_m, first_noise_m);
}

// A climb of the ladder with the heights' noise noise_m: the rungs kept (0: the base alone), and
// whether it stopped on the residual's growth.
struct Climb {
  int kept = 0;
  bool stopped_on_growth = false;
};

// Climbs from the base fit while each rung's residual is within max_residual_growth of noise_m and its
// H agrees with every lower one's (LargestConsistentScale), fitting rungs as it needs them (`more`).
template <typename More>
Climb ClimbLadder(const Setup& setup, const JetFitResult& first, const std::vector<Rung>& rungs,
                  double noise_m, More more) {
  const ScaleSelectionOptions& scale = setup.options.scale;
  // The intervals' noise has a floor (an exact fit's residual may be 0); the residual's growth is
  // judged against the noise itself, so that exact (double) samples keep their rings.
  const double interval_noise_m = std::max(noise_m, 1e-3 * setup.determined_options.coordinate_precision_m);
  std::vector<ScaleEstimate> ladder{EstimateOf(first, interval_noise_m)};
  Climb climb;
  for (size_t i = 0; i < rungs.size() || more(); ++i) {
    const Rung& rung = rungs[i];
    if (rung.noise_m > scale.max_residual_growth * noise_m) {
      climb.stopped_on_growth = true;
      break;
    }
    ladder.push_back(EstimateOf(rung.fit, interval_noise_m));
    if (LargestConsistentScale(ladder, scale.interval_half_width) < static_cast<int>(ladder.size()) - 1)
      break;
    climb.kept = static_cast<int>(i) + 1;
  }
  return climb;
}

// The patch radius the ladder selects at pilot v, m (0: the base neighbourhood). The heights' noise is
// the base fit's residual (the smallest patch, the least truncation); where the climb stops on the
// residual's growth, the rungs above are fitted up to 8x the base's residual and, where the residual
// levels off (PilotNoise), the ladder is climbed again with that noise.
double PilotRadius(const Setup& setup, int v, Scratch& s) {
  const Eigen::Vector3d prior_normal = PriorNormal(setup, v);
  const std::vector<int> base = Neighbourhood(setup, v, s);
  const std::optional<JetFitResult> first = LadderFit(setup, v, prior_normal, base, s);
  if (!first) return 0;
  const auto& positions = setup.samples.positions_m;
  double base_radius = 0;
  for (int id : base) base_radius = std::max(base_radius, (positions[id] - positions[v]).norm());
  const double base_noise_m =
      ResidualPerFreedom(*first, base.size(), JetCoefficientCount(setup.options.jet_degree));
  std::vector<Rung> rungs;
  auto more = [&] { return AddRung(setup, v, prior_normal, base_radius, rungs, s); };
  Climb climb = ClimbLadder(setup, *first, rungs, base_noise_m, more);
  if (climb.stopped_on_growth) {
    while (rungs.back().noise_m <= kNoiseGrowthCap * base_noise_m && more()) {
    }
    const double noise_m = PilotNoise(base_noise_m, rungs, climb.kept);
    if (noise_m > base_noise_m) climb = ClimbLadder(setup, *first, rungs, noise_m, [] { return false; });
  }
  return climb.kept > 0 ? rungs[climb.kept - 1].radius_m : 0.0;
}

// The first of `vertices` (in their order) in each (cube of cell_m, sheet).
std::vector<int> FirstPerCell(const Setup& setup, const std::vector<int>& vertices, double cell_m) {
  CellMap first;
  std::vector<int> out;
  for (int v : vertices) {
    const CellKey key = CellOf(setup.samples.positions_m[v], cell_m, SheetOf(setup, v));
    if (first.try_emplace(key, static_cast<int>(out.size())).second) out.push_back(v);
  }
  return out;
}

// levels[0] every finite point, then subsamples at cells doubling from 2 spacings, up to what the
// ladder's largest patches need. Each level is taken from the one before: the cubes nest (halving a
// double is exact), so the first vertex of a cube is the first of its sub-cubes' first vertices.
// The part of a tile's complete box made of whole cubes of cell_m: where its level holds the same
// points as the whole input's.
Eigen::AlignedBox3d WholeCells(const Eigen::AlignedBox3d& box_m, double cell_m) {
  const Eigen::Vector3d low = (box_m.min() / cell_m).array().ceil() * cell_m;
  const Eigen::Vector3d high = (box_m.max() / cell_m).array().floor() * cell_m;
  return Eigen::AlignedBox3d(low, high);
}

void BuildLevels(Setup& setup, double spacing_m) {
  PointLevel all;
  all.vertices = setup.finite_ids;
  all.index = setup.index.get();
  all.area_per_point_m2 = spacing_m * spacing_m;
  setup.levels.push_back(std::move(all));
  std::vector<int> previous;
  for (int v : setup.finite_ids) {
    if (SheetOf(setup, v) >= 0) previous.push_back(v);
  }
  const TileContext* tile = setup.options.tile;
  const double point_count = tile ? double(tile->finite_point_count) : double(setup.finite_ids.size());
  const double total_area_m2 = spacing_m * spacing_m * point_count;
  const std::vector<double> cells = LevelCellSizes(setup.options, spacing_m);
  for (size_t i = 0; i < cells.size(); ++i) {
    PointLevel level;
    level.cell_m = cells[i];
    level.vertices = FirstPerCell(setup, previous, level.cell_m);
    if (level.vertices.empty()) break;
    previous = level.vertices;
    const double level_count = tile ? double(tile->level_point_counts.at(i)) : double(level.vertices.size());
    level.area_per_point_m2 = total_area_m2 / level_count;
    for (int v : level.vertices) level.points.push_back(setup.samples.positions_m[v]);
    level.owned = std::make_unique<PointIndex>(level.points);
    if (tile) level.owned->SetCompleteBox(WholeCells(tile->complete_box_m, level.cell_m));
    level.index = level.owned.get();
    setup.levels.push_back(std::move(level));
  }
}

// Every fitted vertex's patch radius: the (lower) median of those chosen by the pilots of its cube and
// of the 26 around it, on its sheet (0 where none is). Every vertex of a cube has the same, so it is
// worked out once per cube.
void SpreadPilotRadii(Setup& setup, const std::vector<int>& pilots, const std::vector<double>& radii,
                      double cell_m, const std::vector<int>& fitted) {
  std::unordered_map<CellKey, double, CellKeyHash> by_cell;
  std::vector<CellKey> cells;
  for (size_t i = 0; i < pilots.size(); ++i) {
    cells.push_back(CellOf(setup.samples.positions_m[pilots[i]], cell_m, SheetOf(setup, pilots[i])));
    by_cell.emplace(cells.back(), radii[i]);
  }
  std::vector<double> median(cells.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, cells.size(), 256),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) {
                        const CellKey& c = cells[i];
                        double around[27];
                        int count = 0;
                        for (int dz = -1; dz <= 1; ++dz) {
                          for (int dy = -1; dy <= 1; ++dy) {
                            for (int dx = -1; dx <= 1; ++dx) {
                              const auto it = by_cell.find({c.x + dx, c.y + dy, c.z + dz, c.sheet});
                              if (it != by_cell.end()) around[count++] = it->second;
                            }
                          }
                        }
                        // The lower median: robust to a pilot whose ladder stopped early by chance or ran
                        // long.
                        std::nth_element(around, around + (count - 1) / 2, around + count);
                        median[i] = around[(count - 1) / 2];  // count >= 1: the cube's own pilot
                      }
                    });
  for (size_t i = 0; i < cells.size(); ++i) by_cell[cells[i]] = median[i];
  setup.patch_radius_m.assign(setup.samples.VertexCount(), 0.f);
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, fitted.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const int v = fitted[i];
          const auto it = by_cell.find(CellOf(setup.samples.positions_m[v], cell_m, SheetOf(setup, v)));
          // Every fitted vertex's cube has a pilot: the pilots are the cubes' first fitted vertices.
          setup.patch_radius_m[v] = it != by_cell.end() ? static_cast<float>(it->second) : 0.f;
        }
      });
}

// Sites: the vertices of a selected patch of radius r share one jet per (site cube, sheet), fitted on
// the patch around the cube's vertex nearest its centre. The site cubes split each pilot cube evenly
// into cubes of at most kSiteCellPerRadius r (so a site lies within one pilot cube and holds one patch
// radius), and their vertices lie within half a diagonal, 0.61 r, of the centre (on a plane through
// it, within 0.49 r), where the jet's derivatives are nearly as good as at its origin
// (tests/geometry/native_jet_fit_test.cc).
constexpr double kSiteCellPerRadius = 0.7;

struct SiteKey {
  CellKey cell;
  float radius_m;
  bool operator==(const SiteKey& o) const { return cell == o.cell && radius_m == o.radius_m; }
};
struct SiteKeyHash {
  size_t operator()(const SiteKey& k) const {
    return CellKeyHash()(k.cell) ^ std::hash<float>()(k.radius_m) * 0x9e3779b97f4a7c15ULL;
  }
};

// Vertex v's site cube (patch radius r > 0, pilot cubes of pilot_cell_m) and its squared distance
// from the cube's centre.
std::pair<SiteKey, double> SiteOf(const Setup& setup, int v, float radius_m, double pilot_cell_m) {
  const double per_pilot_cell = std::ceil(pilot_cell_m / (kSiteCellPerRadius * radius_m));
  const double cell_m = pilot_cell_m / per_pilot_cell;
  const Eigen::Vector3d& p = setup.samples.positions_m[v];
  const CellKey cell = CellOf(p, cell_m, SheetOf(setup, v));
  const Eigen::Vector3d centre = cell_m * (Eigen::Vector3d(double(cell.x), double(cell.y), double(cell.z)) +
                                           Eigen::Vector3d::Constant(0.5));
  return {{cell, radius_m}, (p - centre).squaredNorm()};
}

// The jet on the selected patch around site vertex v.
SharedJet SharedJetAt(const Setup& setup, int v, Scratch& s) {
  SharedJet shared;
  shared.radius_m = setup.patch_radius_m[v];
  const std::vector<int> ids =
      PatchAtRadius(setup, v, shared.radius_m, setup.options.scale.points_per_fit, s);
  shared.point_count = static_cast<int>(ids.size());
  s.points.clear();
  for (int id : ids) s.points.push_back(setup.samples.positions_m[id]);
  JetFitOptions options = setup.fit_options;
  options.fitter = JetFitter::kNative;
  const auto t_fit = Clock::now();
  shared.jet = FitJetPolynomial(s.points, OrientTowards(setup, v, PriorNormal(setup, v)), options);
  s.fit_s += Since(t_fit);
  const JetFitResult& fit = shared.jet.at_origin;
  shared.usable = fit.status == JetFitStatus::kOk && fit.condition <= setup.determined_above_condition &&
                  fit.pca_ratio <= setup.options.max_pca_ratio;
  return shared;
}

void FitSharedJets(Setup& setup, const std::vector<int>& fitted, double pilot_cell_m,
                   tbb::enumerable_thread_specific<Scratch>& scratch) {
  std::vector<std::pair<SiteKey, double>> site_of(fitted.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, fitted.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) {
                        const float radius_m = setup.patch_radius_m[fitted[i]];
                        if (radius_m > 0) site_of[i] = SiteOf(setup, fitted[i], radius_m, pilot_cell_m);
                      }
                    });
  // Sites numbered in the order of their first vertex; each centred on its vertex nearest the cube's
  // centre (the first of them on a tie): deterministic.
  std::unordered_map<SiteKey, int, SiteKeyHash> site_index;
  std::vector<std::pair<int, double>> site_centre;  // vertex, squared distance from the cube's centre
  setup.vertex_jet.assign(setup.samples.VertexCount(), -1);
  for (size_t i = 0; i < fitted.size(); ++i) {
    if (!(setup.patch_radius_m[fitted[i]] > 0)) continue;
    const auto [it, added] = site_index.try_emplace(site_of[i].first, static_cast<int>(site_centre.size()));
    if (added) {
      site_centre.emplace_back(fitted[i], site_of[i].second);
    } else if (site_of[i].second < site_centre[it->second].second) {
      site_centre[it->second] = {fitted[i], site_of[i].second};
    }
    setup.vertex_jet[fitted[i]] = it->second;
  }
  // A site lies in one pilot cube, so a tile's core holds all of a site's vertices or none of them.
  std::vector<char> wanted(site_centre.size(), 0);
  for (size_t i = 0; i < fitted.size(); ++i) {
    if (setup.vertex_jet[fitted[i]] >= 0 && IsCore(setup, fitted[i])) wanted[setup.vertex_jet[fitted[i]]] = 1;
  }
  setup.core_site_count = static_cast<int>(std::count(wanted.begin(), wanted.end(), 1));
  setup.shared_jets.resize(site_centre.size());
  ShareItems(setup.options.share, setup.shared_jets.data(), long(site_centre.size()),
             [&](long begin, long end) {
               tbb::parallel_for(tbb::blocked_range<size_t>(begin, end, 16), [&](const auto& r) {
                 Scratch& s = scratch.local();
                 for (size_t i = r.begin(); i != r.end(); ++i) {
                   if (wanted[i]) setup.shared_jets[i] = SharedJetAt(setup, site_centre[i].first, s);
                 }
               });
             });
}

// Per pilot, whether its ladder is climbed: every pilot, or in a tile those of the cubes of its core
// points and of the 26 around each (SpreadPilotRadii reads those).
std::vector<char> PilotsWanted(const Setup& setup, const std::vector<int>& pilots,
                               const std::vector<int>& fitted, double cell_m) {
  if (!setup.options.tile) return std::vector<char>(pilots.size(), 1);
  std::unordered_map<CellKey, char, CellKeyHash> core_cells;
  for (int v : fitted) {
    if (IsCore(setup, v))
      core_cells.emplace(CellOf(setup.samples.positions_m[v], cell_m, SheetOf(setup, v)), 1);
  }
  std::vector<char> wanted(pilots.size(), 0);
  for (size_t i = 0; i < pilots.size(); ++i) {
    const CellKey c = CellOf(setup.samples.positions_m[pilots[i]], cell_m, SheetOf(setup, pilots[i]));
    for (int dz = -1; dz <= 1 && !wanted[i]; ++dz) {
      for (int dy = -1; dy <= 1 && !wanted[i]; ++dy) {
        for (int dx = -1; dx <= 1 && !wanted[i]; ++dx)
          wanted[i] = core_cells.count({c.x + dx, c.y + dy, c.z + dz, c.sheet}) > 0;
      }
    }
  }
  return wanted;
}

}  // namespace

// The pilots' ladders, then every fitted vertex's patch radius; returns the pilot count.
int SelectPatchRadii(Setup& setup, double spacing_m, tbb::enumerable_thread_specific<Scratch>& scratch) {
  BuildLevels(setup, spacing_m);
  std::vector<int> fitted;
  for (int v : setup.finite_ids) {
    if (IsFitted(setup, v)) fitted.push_back(v);
  }
  const double cell_m = setup.options.pilot_cell_in_spacings * spacing_m;
  const std::vector<int> pilots = FirstPerCell(setup, fitted, cell_m);
  const std::vector<char> wanted = PilotsWanted(setup, pilots, fitted, cell_m);
  std::vector<double> radii(pilots.size());
  ShareItems(setup.options.share, radii.data(), long(pilots.size()), [&](long begin, long end) {
    tbb::parallel_for(tbb::blocked_range<size_t>(begin, end, 16), [&](const tbb::blocked_range<size_t>& r) {
      Scratch& s = scratch.local();
      for (size_t i = r.begin(); i != r.end(); ++i) {
        if (wanted[i]) radii[i] = PilotRadius(setup, pilots[i], s);
      }
    });
  });
  SpreadPilotRadii(setup, pilots, radii, cell_m, fitted);
  FitSharedJets(setup, fitted, cell_m, scratch);
  int core_pilots = 0;
  for (int v : pilots) core_pilots += IsCore(setup, v);
  return core_pilots;
}

std::vector<double> LevelCellSizes(const SurfaceAnalysisOptions& options, double spacing_m) {
  const double base_radius = 1.3 * spacing_m * std::sqrt(std::max(options.neighbours, 32) / M_PI);
  const double largest_radius = base_radius * std::pow(2.0, 0.5 * options.scale.steps);
  std::vector<double> cells;
  for (double cell = 2 * spacing_m; cell <= 0.5 * largest_radius; cell *= 2) cells.push_back(cell);
  return cells;
}

}  // namespace surfcap::analysis_internal
