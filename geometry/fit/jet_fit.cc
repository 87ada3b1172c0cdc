// The only translation unit that includes CGAL's jet fitting (about 30 s and 1 GB to compile).
#include "geometry/fit/jet_fit.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/surface/name_table.h"
#include "geometry/fit/native_jet_fit.h"
#include "geometry/fit/neighbourhood_check.h"
#include "geometry/fit/small_least_squares.h"

namespace surfcap {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;

// CGAL's SvdTraits with fixed-maximum-size matrices (no heap allocation) and a column-pivoting
// Householder QR least-squares solve instead of a Jacobi SVD: same solution (the system is full rank
// once the PCA checks have passed), several times faster. The QR is Eigen's ColPivHouseholderQR
// algorithm written for these sizes (geometry/fit/small_least_squares.h: 0.6 of the time of Eigen's). The
// condition number is QR's estimate |R00 / Rnn|, 0.2-0.8 of the SVD's (measured
// with CGAL 5.5.1 on jittered grids; tests/geometry/fit/jet_fit_test.cc holds it within 0.05-2x). Do not solve the
// normal equations: that squares the condition number and fails on exact grids.
constexpr int kMaxFitPoints = kLeastSquaresMaxRows;
struct FixedQrTraits {
  using FT = double;
  struct Matrix {
    SmallLeastSquares system;  // solve() overwrites it
    Matrix(std::size_t rows, std::size_t cols) {
      system.rows = static_cast<int>(rows);
      system.columns = static_cast<int>(cols);
    }
    void set(std::size_t i, std::size_t j, double v) { system.a[j][i] = v; }
  };
  struct Vector {
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxFitPoints, 1> v;
    explicit Vector(std::size_t n) : v(n) {}
    void set(std::size_t i, double x) { v(i) = x; }
    double operator()(std::size_t i) const { return v(i); }
    double* vector() { return v.data(); }
  };
  static double solve(Matrix& M, Vector& B) { return Solve(M, B).condition; }
  /// The solve with its residual (FastFitter keeps it; CGAL's interface only takes the condition).
  static LeastSquaresSolution Solve(Matrix& M, Vector& B) {
    std::copy(B.v.data(), B.v.data() + M.system.rows, M.system.b);
    const LeastSquaresSolution solution = SolveLeastSquares(M.system);
    B.v.head(M.system.columns) = solution.x.head(M.system.columns);
    return solution;
  }
};

// CGAL's Monge_via_jet_fitting on FixedQrTraits with one step done without std::pow. CGAL's
// fill_matrix evaluates every entry x^(k-i) y^i / ((k-i)! i! p^k) with three std::pow calls (1,440
// calls per fit at d = 4, k = 32, half of the fit's time once the solve is QR: issue 6's profile); this
// fills the same matrix from running products, which differ from pow's results in the last bit at
// most. Every other step is CGAL's own, called in CGAL's order: compute_PCA, solve_linear_system (the
// traits' QR and the preconditioning undone), compute_Monge_basis and compute_Monge_coefficients.
class FastFitter : public CGAL::Monge_via_jet_fitting<Kernel, Kernel, FixedQrTraits> {
  using Base = CGAL::Monge_via_jet_fitting<Kernel, Kernel, FixedQrTraits>;

 public:
  /// As Base::operator(): the Monge form of degree dprime of a jet of degree d fitted to [begin, end).
  Monge_form operator()(std::vector<Kernel::Point_3>::const_iterator begin,
                        std::vector<Kernel::Point_3>::const_iterator end, std::size_t d, std::size_t dprime) {
    this->deg = static_cast<int>(d);
    this->deg_monge = static_cast<int>(dprime);
    this->nb_d_jet_coeff = static_cast<int>((d + 1) * (d + 2) / 2);
    this->nb_input_pts = static_cast<int>(end - begin);
    Monge_form monge_form;
    monge_form.set_up(dprime);
    LAMatrix M(this->nb_input_pts, this->nb_d_jet_coeff);
    LAVector Z(this->nb_input_pts);
    this->compute_PCA(begin, end);
    FillMatrix(begin, end, d, M, Z);
    SolveLinearSystem(M, Z);
    this->compute_Monge_basis(Z.vector(), monge_form);
    if (dprime >= 3) this->compute_Monge_coefficients(Z.vector(), dprime, monge_form);
    return monge_form;
  }

  /// RMS residual of the last fit, m.
  double residual_rms_m() const { return residual_rms_m_; }

 private:
  // Base::solve_linear_system (the traits' solve, then the preconditioning undone, in CGAL's order),
  // keeping the residual.
  void SolveLinearSystem(LAMatrix& M, LAVector& Z) {
    const LeastSquaresSolution solution = FixedQrTraits::Solve(M, Z);
    this->condition_nb = solution.condition;
    residual_rms_m_ = solution.residual_norm / std::sqrt(static_cast<double>(this->nb_input_pts));
    for (int k = 0; k <= this->deg; ++k) {  // std::pow as CGAL has it: the same bits
      for (int i = 0; i <= k; ++i)
        Z.set(k * (k + 1) / 2 + i, Z(k * (k + 1) / 2 + i) / std::pow(this->preconditionning, k));
    }
  }
  double residual_rms_m_ = -1;

  // Base::fill_matrix with the same transform, the same preconditioning and the same monomial
  // order (column k(k+1)/2 + i holds x^(k-i) y^i / ((k-i)! i! p^k)), powers by multiplication.
  void FillMatrix(std::vector<Kernel::Point_3>::const_iterator begin,
                  std::vector<Kernel::Point_3>::const_iterator end, std::size_t d, LAMatrix& M, LAVector& Z) {
    constexpr int kMaxDegree = 4;
    const Kernel::Point_3 point0 = *begin;
    this->translate_p0 = Aff_transformation(CGAL::TRANSLATION, Kernel::Point_3(0, 0, 0) - point0);
    const Aff_transformation world_to_fitting = this->change_world2fitting * this->translate_p0;
    std::array<Kernel::Point_3, kMaxFitPoints> local;
    double precond = 0;
    int n = 0;
    for (auto it = begin; it != end; ++it, ++n) {
      local[n] = world_to_fitting(*it);
      precond += std::abs(local[n].x()) + std::abs(local[n].y());
    }
    precond /= 2 * this->nb_input_pts;
    this->preconditionning = precond;
    double p_pow[kMaxDegree + 1], fact[kMaxDegree + 1];
    p_pow[0] = fact[0] = 1;
    for (int k = 1; k <= kMaxDegree; ++k) {
      p_pow[k] = p_pow[k - 1] * precond;
      fact[k] = fact[k - 1] * k;
    }
    for (int row = 0; row < n; ++row) {
      const double x = local[row].x(), y = local[row].y();
      Z.set(row, local[row].z());
      double x_pow[kMaxDegree + 1], y_pow[kMaxDegree + 1];
      x_pow[0] = y_pow[0] = 1;
      for (std::size_t k = 1; k <= d; ++k) {
        x_pow[k] = x_pow[k - 1] * x;
        y_pow[k] = y_pow[k - 1] * y;
      }
      for (std::size_t k = 0; k <= d; ++k) {
        for (std::size_t i = 0; i <= k; ++i) {
          M.set(row, k * (k + 1) / 2 + i, x_pow[k - i] * y_pow[i] / (fact[i] * fact[k - i] * p_pow[k]));
        }
      }
    }
  }
};
using BaselineFitter = CGAL::Monge_via_jet_fitting<Kernel>;  // CGAL's default Eigen_svd traits

Eigen::Vector3d ToEigen(const Kernel::Vector_3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d ToEigen(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

template <typename Fitter>
void Extract(const Fitter& fitter, typename Fitter::Monge_form form, const Eigen::Vector3d& orient_towards,
             JetFitResult& result);

}  // namespace

namespace {

const NameTable<JetFitter> kJetFitterNames{
    {JetFitter::kFixedQr, "cgal"}, {JetFitter::kCgalDefault, "cgal-default"}, {JetFitter::kNative, "native"}};

}  // namespace

const char* JetFitterName(JetFitter fitter) { return kJetFitterNames.Name(fitter); }
JetFitter ParseJetFitter(const std::string& name) { return kJetFitterNames.Parse(name); }

int JetCoefficientCount(int jet_degree) { return (jet_degree + 1) * (jet_degree + 2) / 2; }

void JetFitOptions::Check() const {
  if (jet_degree < 2 || jet_degree > 4) {
    throw std::invalid_argument("jet degree must be 2, 3 or 4 (got " + std::to_string(jet_degree) + ")");
  }
  if (!(max_condition > 1)) throw std::invalid_argument("the condition-number limit must exceed 1");
}

JetFitResult FitJet(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& orient_towards,
                    const JetFitOptions& options) {
  if (options.fitter == JetFitter::kNative && static_cast<int>(points_m.size()) <= kNativeJetMaxPoints) {
    return FitJetNative(points_m, orient_towards, options);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca;
  if (auto failure = CheckNeighbourhood(points_m, options.jet_degree, pca)) return *failure;
  JetFitResult result;
  std::vector<Kernel::Point_3> points;
  points.reserve(points_m.size());
  for (const Eigen::Vector3d& p : points_m) points.emplace_back(p.x(), p.y(), p.z());

  const bool fast = options.fitter == JetFitter::kFixedQr &&
                    static_cast<int>(points.size()) <= kMaxFitPoints && options.jet_degree <= 4;
  if (fast) {
    FastFitter fitter;
    Extract(fitter, fitter(points.begin(), points.end(), options.jet_degree, 2), orient_towards, result);
    result.residual_rms_m = fitter.residual_rms_m();
  } else {
    BaselineFitter fitter;
    Extract(fitter, fitter(points.begin(), points.end(), options.jet_degree, 2), orient_towards, result);
  }
  return ClassifyFit(result, options);
}

namespace {

template <typename Fitter>
void Extract(const Fitter& fitter, typename Fitter::Monge_form form, const Eigen::Vector3d& orient_towards,
             JetFitResult& result) {
  form.comply_wrt_given_normal(Kernel::Vector_3(orient_towards.x(), orient_towards.y(), orient_towards.z()));

  result.origin_m = ToEigen(form.origin());
  result.d1 = ToEigen(form.maximal_principal_direction());
  result.d2 = ToEigen(form.minimal_principal_direction());
  result.normal = ToEigen(form.normal_direction());
  result.k1_per_m = form.principal_curvatures(0);
  result.k2_per_m = form.principal_curvatures(1);
  result.condition = fitter.condition_number();
  const double l2 = fitter.pca_basis(1).first, l3 = fitter.pca_basis(2).first;
  result.pca_ratio = l2 > 0 ? l3 / l2 : 1.0;
}

}  // namespace
}  // namespace surfcap
