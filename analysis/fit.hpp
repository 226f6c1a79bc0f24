#pragma once
// Weighted least-squares polynomial fits of one column of a results table against another: the paper's
// quadratic fits of drag against V and linear fits against D (Eigen underneath).
#include <string>
#include <vector>

namespace gd::analysis {

struct PolyFit {
  std::vector<double> coefficients;  // c0 + c1 x + c2 x^2 + ...
  std::vector<double> errors;        // their standard errors
  double chi2 = 0.0;                 // sum of squared (weighted) residuals
  int dof = 0;                       // points - coefficients
  double r2 = 0.0;                   // coefficient of determination (weighted)
};

// Fits y(x) with a polynomial of the given degree. sigma empty: unweighted, the errors scaled by the residuals;
// otherwise weights 1/sigma^2 and the errors from the covariance (chi2/dof tells the fit's quality). Throws
// std::invalid_argument with fewer points than coefficients or a sigma that is not positive.
PolyFit fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma,
                       int degree);

}  // namespace gd::analysis
