// Phase A, noise: the heights' noise over a mesh, estimated once before the fits from the base fits of
// up to a thousand vertices, so that the mesh check (FitContext::noise_m) allows for the part's noise
// and not each fit's own residual. Reads the Setup; returns the estimate.

#include "geometry/analysis/surface_analysis_impl.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace surfcap::analysis_internal {

// The heights' noise on a mesh, m: the median RMS residual (per degree of freedom) of the fits on
// the base neighbourhoods of up to kNoiseSamples vertices spread evenly over the fitted ones; float
// rounding on an exact CAD tessellation, the scanner's noise on a scan's. The mesh check lets the
// mesh neighbours scatter about the fit by that much (FitContext::noise_m): a 1 mm grid of WP2 with
// 0.01 mm of noise had 76 % of its points fit_off_mesh without it. Estimated over the part, not per
// fit: a fit across a crease or a coarse fillet has a large residual of its own, which must not
// excuse it (allowing each fit its own residual left 95 of the filleted box's vertices wrong but ok).
// 0 where the fitter reports no residual (--fitter cgal-default: the check stays as strict as on CAD).
constexpr int kNoiseSamples = 1000;

double MeshNoise(const Setup& setup, tbb::enumerable_thread_specific<Scratch>& scratch) {
  std::vector<int> fitted;
  for (int v : setup.finite_ids) {
    if (IsFitted(setup, v)) fitted.push_back(v);
  }
  if (fitted.empty()) return 0;
  const size_t step = std::max<size_t>(1, fitted.size() / kNoiseSamples);
  std::vector<double> noise((fitted.size() + step - 1) / step, -1);
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, noise.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
        Scratch& s = scratch.local();
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const int v = fitted[i * step];
          s.points.clear();
          for (int id : Neighbourhood(setup, v, s)) s.points.push_back(setup.samples.positions_m[id]);
          const JetFitResult fit =
              FitJet(s.points, OrientTowards(setup, v, PriorNormal(setup, v)), setup.fit_options);
          const double n = static_cast<double>(s.points.size());
          const double dof = n - JetCoefficientCount(setup.options.jet_degree);
          if (fit.status == JetFitStatus::kOk && fit.residual_rms_m >= 0 && dof > 0)
            noise[i] = fit.residual_rms_m * std::sqrt(n / dof);
        }
      });
  noise.erase(std::remove(noise.begin(), noise.end(), -1.0), noise.end());
  if (noise.empty()) return 0;
  std::nth_element(noise.begin(), noise.begin() + noise.size() / 2, noise.end());
  return noise[noise.size() / 2];
}

}  // namespace surfcap::analysis_internal
