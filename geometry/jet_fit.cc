// The only translation unit that includes CGAL's jet fitting (about 30 s and 1 GB to compile).
#include "geometry/jet_fit.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/native_jet_fit.h"
#include "geometry/neighbourhood_check.h"

namespace surfcap {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;

// CGAL's SvdTraits with fixed-maximum-size matrices (no heap allocation) and a column-pivoting
// Householder QR least-squares solve instead of a Jacobi SVD: same solution (the system is full rank
// once the PCA checks have passed), several times faster. The condition number is QR's estimate
// |R00 / Rnn|, 0.2-0.8 of the SVD's (DESIGN.md). Do not solve the normal equations: that squares the
// condition number and fails on exact grids.
constexpr int kMaxFitPoints = 128;
constexpr int kMaxJetCoefficients = 15;  // degree 4
struct FixedQrTraits {
  using FT = double;
  struct Matrix {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxFitPoints, kMaxJetCoefficients>
        m;
    Matrix(std::size_t rows, std::size_t cols) : m(rows, cols) {}
    void set(std::size_t i, std::size_t j, double v) { m(i, j) = v; }
  };
  struct Vector {
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxFitPoints, 1> v;
    explicit Vector(std::size_t n) : v(n) {}
    void set(std::size_t i, double x) { v(i) = x; }
    double operator()(std::size_t i) const { return v(i); }
    double* vector() { return v.data(); }
  };
  static double solve(const Matrix& M, Vector& B) {
    const Eigen::ColPivHouseholderQR<decltype(Matrix::m)> qr(M.m);
    const auto diagonal = qr.matrixQR().diagonal().cwiseAbs();
    const double smallest = diagonal.minCoeff();
    B.v.head(M.m.cols()) = qr.solve(B.v);
    return smallest > 0 ? diagonal.maxCoeff() / smallest : std::numeric_limits<double>::infinity();
  }
};

using FastFitter = CGAL::Monge_via_jet_fitting<Kernel, Kernel, FixedQrTraits>;
using BaselineFitter = CGAL::Monge_via_jet_fitting<Kernel>;  // CGAL's default Eigen_svd traits

Eigen::Vector3d ToEigen(const Kernel::Vector_3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d ToEigen(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }


template <typename Fitter>
void Extract(const Fitter& fitter, typename Fitter::Monge_form form, const Eigen::Vector3d& orient_towards,
             JetFitResult& result);

}  // namespace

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
                    static_cast<int>(points.size()) <= kMaxFitPoints &&
                    JetCoefficientCount(options.jet_degree) <= kMaxJetCoefficients;
  if (fast) {
    FastFitter fitter;
    Extract(fitter, fitter(points.begin(), points.end(), options.jet_degree, 2), orient_towards, result);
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
