#include "analysis/fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace gd::analysis {

PolyFit fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma,
                       int degree) {
  const auto n = static_cast<Eigen::Index>(x.size()), m = static_cast<Eigen::Index>(degree + 1);
  if (degree < 0 || y.size() != x.size() || (!sigma.empty() && sigma.size() != x.size()))
    throw std::invalid_argument("fit: x, y and sigma must have one value per point, and the degree be >= 0");
  if (n < m) throw std::invalid_argument("fit: " + std::to_string(n) + " points cannot fix " + std::to_string(m) +
                                         " coefficients");
  Eigen::MatrixXd A(n, m);
  Eigen::VectorXd b(n), w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!sigma.empty() && !(sigma[i] > 0 && std::isfinite(sigma[i])))
      throw std::invalid_argument("fit: sigma must be positive and finite (point " + std::to_string(i) + ")");
    w(i) = sigma.empty() ? 1.0 : 1.0 / sigma[i];
    double p = 1.0;
    for (Eigen::Index k = 0; k < m; ++k, p *= x[i]) A(i, k) = w(i) * p;
    b(i) = w(i) * y[i];
  }
  // QR for the solution (well conditioned for the small degrees used); the covariance from (A^T A)^-1.
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd r = A * c - b;
  PolyFit f;
  f.chi2 = r.squaredNorm();
  f.dof = static_cast<int>(n - m);
  Eigen::MatrixXd cov = (A.transpose() * A).inverse();
  if (sigma.empty()) cov *= f.dof > 0 ? f.chi2 / f.dof : 0.0;
  // R^2 against the weighted mean of y (weights w^2 = 1/sigma^2).
  double sw = 0.0, swy = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) sw += w(i) * w(i), swy += w(i) * w(i) * y[i];
  const double mean = swy / sw;
  double total = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) total += std::pow(w(i) * (y[i] - mean), 2);
  f.r2 = total > 0 ? 1.0 - f.chi2 / total : 1.0;
  for (Eigen::Index k = 0; k < m; ++k) {
    f.coefficients.push_back(c(k));
    f.errors.push_back(std::sqrt(cov(k, k)));
  }
  return f;
}

}  // namespace gd::analysis
