// SPDX-License-Identifier: MIT
// least_squares_fit<S>: (weighted) linear least squares y = Xβ with standard errors, covariance and R², and the
// convenience fits of docs/model.md §1.14: polynomial (linear, quadratic) and h = h0·exp(−x/x0) (log-linear and
// Levenberg–Marquardt), the latter returning exponential_fit<S>.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::analysis {

template <class S = double>
struct least_squares_fit {
  using vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  using matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  vector beta;                 ///< the coefficients, in the order of the columns of X
  vector standard_error;       ///< √diag(covariance)
  matrix covariance;           ///< σ²·(XᵀWX)⁻¹
  matrix unscaled_covariance;  ///< (XᵀWX)⁻¹: the covariance if the weights are known inverse variances 1/σ_i²
  S rss{};                     ///< Σ w_i (y_i − x_iᵀβ)²
  S residual_variance{};       ///< σ² = rss/(n − p)
  /// 1 − rss/tss, tss = Σ w_i (y_i − ȳ_w)² about the weighted mean: meaningful when X has an intercept column.
  /// 1 when rss = tss = 0 (constant data fitted exactly).
  S r_squared{};
  std::size_t n = 0;  ///< points used (weight > 0)
  std::size_t p = 0;  ///< coefficients

  std::size_t degrees_of_freedom() const noexcept { return n - p; }

  /// Ordinary least squares: minimises Σ (y_i − x_iᵀβ)². See the weighted overload.
  static least_squares_fit solve(matrix const& X, vector const& y) { return solve(X, y, vector::Ones(y.size())); }

  /// Weighted least squares: minimises Σ w_i (y_i − x_iᵀβ)² with w_i ≥ 0 (0 drops a point). The weights are
  /// relative: σ² is estimated from the residuals, so scaling all w changes neither β nor the errors. Solved by
  /// column-pivoting QR of √W·X with equilibrated columns. Throws invalid_argument for mismatched sizes, p = 0,
  /// non-finite data or weights, negative weights, or n ≤ p points of positive weight (σ² needs n − p ≥ 1);
  /// numerical_error for a singular design (rank < p at a relative pivot threshold of 1e-12 after scaling every
  /// column to unit norm, i.e. condition number ≳ 1e12).
  static least_squares_fit solve(matrix const& X, vector const& y, vector const& w) {
    Eigen::Index const rows = X.rows(), cols = X.cols();
    if (y.size() != rows || w.size() != rows)
      throw invalid_argument(polygrain::detail::concat("least_squares: X has ", rows, " rows but y has ", y.size(),
                                                       " values and w ", w.size()));
    if (cols == 0) throw invalid_argument("least_squares: the design matrix has no columns");
    std::size_t used = 0;
    for (Eigen::Index r = 0; r < rows; ++r) {
      if (!std::isfinite(y(r)))
        throw invalid_argument(polygrain::detail::concat("least_squares: y[", r, "] = ", y(r), " is not finite"));
      if (!(w(r) >= 0) || !std::isfinite(w(r)))
        throw invalid_argument(
            polygrain::detail::concat("least_squares: weight w[", r, "] = ", w(r), " must be finite and >= 0"));
      for (Eigen::Index c = 0; c < cols; ++c)
        if (!std::isfinite(X(r, c)))
          throw invalid_argument(
              polygrain::detail::concat("least_squares: X(", r, ", ", c, ") = ", X(r, c), " is not finite"));
      if (w(r) > 0) ++used;
    }
    if (used <= std::size_t(cols))
      throw invalid_argument(polygrain::detail::concat("least_squares: ", used, " points of positive weight for ", cols,
                                                       " coefficients; need more points than coefficients"));
    vector const sw = w.cwiseSqrt();
    matrix A = sw.asDiagonal() * X;
    vector const b = sw.cwiseProduct(y);
    vector scale(cols);
    for (Eigen::Index c = 0; c < cols; ++c) {
      S const norm = A.col(c).norm();
      if (!(norm > 0))
        throw numerical_error(polygrain::detail::concat("least_squares: singular design: column ", c,
                                                        " is zero at every point of positive weight"));
      scale(c) = 1 / norm;
      A.col(c) *= scale(c);
    }
    Eigen::ColPivHouseholderQR<matrix> qr(A);
    qr.setThreshold(S(1e-12));
    if (qr.rank() < cols)
      throw numerical_error(polygrain::detail::concat("least_squares: singular design: rank ", qr.rank(), " of ", cols,
                                                      " columns (collinear or constant columns?)"));
    least_squares_fit f;
    f.n = used;
    f.p = std::size_t(cols);
    f.beta = scale.cwiseProduct(vector(qr.solve(b)));
    // (AᵀA)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ for A P = Q R; then undo the column scaling D: (XᵀWX)⁻¹ = D (AᵀA)⁻¹ D.
    matrix const R = qr.matrixR().topLeftCorner(cols, cols).template triangularView<Eigen::Upper>();
    matrix const Rinv = R.template triangularView<Eigen::Upper>().solve(matrix::Identity(cols, cols));
    matrix const inner = Rinv * Rinv.transpose();
    matrix const permuted = qr.colsPermutation() * inner * qr.colsPermutation().transpose();
    f.unscaled_covariance = scale.asDiagonal() * permuted * scale.asDiagonal();
    vector const resid = y - X * f.beta;
    f.rss = (w.array() * resid.array().square()).sum();
    f.residual_variance = f.rss / S(f.n - f.p);
    f.covariance = f.residual_variance * f.unscaled_covariance;
    f.standard_error = f.covariance.diagonal().cwiseMax(S(0)).cwiseSqrt();
    S const ybar = (w.array() * y.array()).sum() / w.sum();
    S const tss = (w.array() * (y.array() - ybar).square()).sum();
    f.r_squared = tss > 0 ? 1 - f.rss / tss : (f.rss == 0 ? S(1) : std::numeric_limits<S>::quiet_NaN());
    return f;
  }

  /// xᵀβ for one row of regressors (p values). A plain loop: GCC 12 warns (falsely) inside Eigen's vectorised
  /// dot product of two dynamic 2-vectors.
  S predict(vector const& regressors) const {
    if (regressors.size() != beta.size())
      throw invalid_argument(polygrain::detail::concat("least_squares_fit::predict: ", regressors.size(),
                                                       " regressors for ", beta.size(), " coefficients"));
    S s = 0;
    for (Eigen::Index k = 0; k < beta.size(); ++k) s += regressors(k) * beta(k);
    return s;
  }
};

/// Result of fitting h = h0·exp(−x/x0).
template <class S = double>
struct exponential_fit {
  S h0{}, x0{};
  S se_h0{}, se_x0{};
  S cov_h0_x0{};  ///< covariance of (h0, x0)
  S rss{};        ///< Σ (ln h_i − ln ĥ_i)² for the log fit, Σ (h_i − ĥ_i)² for the nonlinear fit
  S r_squared{};  ///< R² in the space of the fit (ln h, resp. h)
  std::size_t n = 0;
  std::size_t iterations = 0;  ///< Levenberg–Marquardt iterations (0 for the log fit)

  S operator()(S x) const { return h0 * std::exp(-x / x0); }
};

namespace detail {
template <class S>
void check_xy(char const* who, std::vector<S> const& x, std::vector<S> const& y) {
  if (x.size() != y.size())
    throw invalid_argument(polygrain::detail::concat(who, ": x has ", x.size(), " values but y has ", y.size()));
}
template <class S>
typename least_squares_fit<S>::vector to_eigen(std::vector<S> const& v) {
  typename least_squares_fit<S>::vector r(Eigen::Index(v.size()));
  for (std::size_t k = 0; k < v.size(); ++k) r(Eigen::Index(k)) = v[k];
  return r;
}
}  // namespace detail

/// y = b0 + b1 x + … + b_d x^d: beta(k) is the coefficient of x^k. Empty weights = unweighted. Errors as
/// least_squares_fit::solve (also for x.size() ≠ y.size(), or weights of another size).
template <class S>
least_squares_fit<S> fit_polynomial(std::vector<S> const& x, std::vector<S> const& y, unsigned degree,
                                    std::vector<S> const& weights = {}) {
  detail::check_xy("fit_polynomial", x, y);
  if (!weights.empty() && weights.size() != x.size())
    throw invalid_argument(
        polygrain::detail::concat("fit_polynomial: ", x.size(), " points but ", weights.size(), " weights"));
  for (std::size_t r = 0; r < x.size(); ++r)
    if (!std::isfinite(x[r]))
      throw invalid_argument(polygrain::detail::concat("fit_polynomial: x[", r, "] = ", x[r], " is not finite"));
  using matrix = typename least_squares_fit<S>::matrix;
  matrix X(Eigen::Index(x.size()), Eigen::Index(degree) + 1);
  for (std::size_t r = 0; r < x.size(); ++r) {
    S power = 1;
    for (unsigned k = 0; k <= degree; ++k, power *= x[r]) X(Eigen::Index(r), Eigen::Index(k)) = power;
  }
  auto const yy = detail::to_eigen(y);
  return weights.empty() ? least_squares_fit<S>::solve(X, yy)
                         : least_squares_fit<S>::solve(X, yy, detail::to_eigen(weights));
}

/// y = b0 + b1 x.
template <class S>
least_squares_fit<S> fit_linear(std::vector<S> const& x, std::vector<S> const& y, std::vector<S> const& weights = {}) {
  return fit_polynomial(x, y, 1, weights);
}

/// y = b0 + b1 x + b2 x².
template <class S>
least_squares_fit<S> fit_quadratic(std::vector<S> const& x, std::vector<S> const& y,
                                   std::vector<S> const& weights = {}) {
  return fit_polynomial(x, y, 2, weights);
}

/// h = h0·exp(−x/x0) by the linear regression ln h = ln h0 − x/x0 (which weights relative errors equally: the
/// right model for multiplicative noise). Errors by the delta method: se_h0 = h0·se(ln h0), se_x0 = x0²·se(1/x0).
/// Throws invalid_argument for h ≤ 0 or the errors of fit_linear; numerical_error when ln h changes by less than
/// 1e-12·max(1, |ln h0|) over the range of x (x0 = ∞ to round-off). A positive slope gives x0 < 0 (growth),
/// returned as is.
template <class S>
exponential_fit<S> fit_exponential_log(std::vector<S> const& x, std::vector<S> const& h) {
  detail::check_xy("fit_exponential_log", x, h);
  std::vector<S> lnh(h.size());
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (!(h[k] > 0) || !std::isfinite(h[k]))
      throw invalid_argument(polygrain::detail::concat("fit_exponential_log: h[", k, "] = ", h[k],
                                                       " must be finite and > 0 to take its logarithm"));
    lnh[k] = std::log(h[k]);
  }
  auto const lin = fit_linear(x, lnh);
  S const b0 = lin.beta(0), b1 = lin.beta(1);
  auto const [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  if (!(std::abs(b1) * (*xmax - *xmin) > S(1e-12) * std::max(S(1), std::abs(b0))))
    throw numerical_error(polygrain::detail::concat("fit_exponential_log: the slope of ln h is 0 to round-off (", b1,
                                                    "): x0 is undefined"));
  exponential_fit<S> e;
  e.h0 = std::exp(b0);
  e.x0 = -1 / b1;
  // d h0/d b0 = h0, d x0/d b1 = 1/b1² = x0².
  e.se_h0 = e.h0 * lin.standard_error(0);
  e.se_x0 = e.x0 * e.x0 * lin.standard_error(1);
  e.cov_h0_x0 = e.h0 * e.x0 * e.x0 * lin.covariance(0, 1);
  e.rss = lin.rss;
  e.r_squared = lin.r_squared;
  e.n = lin.n;
  return e;
}

/// h = h0·exp(−x/x0) by nonlinear least squares, Σ (h_i − h0·exp(−x_i/x0))² minimised by Levenberg–Marquardt in
/// (h0, k = 1/x0) from the start (h0_start, x0_start), x0_start ≠ 0. Errors from σ² = rss/(n − 2) and the
/// Jacobian at the minimum, transformed to x0 by the delta method. Throws invalid_argument for n ≤ 2,
/// non-finite data or a bad start; numerical_error if it does not converge in 200 iterations or the Jacobian
/// is singular at the minimum.
template <class S>
exponential_fit<S> fit_exponential_nonlinear(std::vector<S> const& x, std::vector<S> const& h, S h0_start, S x0_start) {
  detail::check_xy("fit_exponential_nonlinear", x, h);
  std::size_t const n = x.size();
  if (n <= 2)
    throw invalid_argument(
        polygrain::detail::concat("fit_exponential_nonlinear: ", n, " points for 2 coefficients; need at least 3"));
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(x[k]) || !std::isfinite(h[k]))
      throw invalid_argument(
          polygrain::detail::concat("fit_exponential_nonlinear: point ", k, " (", x[k], ", ", h[k], ") is not finite"));
  if (!std::isfinite(h0_start) || !std::isfinite(x0_start) || x0_start == 0)
    throw invalid_argument(polygrain::detail::concat("fit_exponential_nonlinear: bad start h0 = ", h0_start,
                                                     ", x0 = ", x0_start, " (finite, x0 != 0)"));
  using m2 = Eigen::Matrix<S, 2, 2>;
  using v2 = Eigen::Matrix<S, 2, 1>;
  auto rss_at = [&](S a, S k) {
    S s = 0;
    for (std::size_t i = 0; i < n; ++i) {
      S const r = h[i] - a * std::exp(-k * x[i]);
      s += r * r;
    }
    return s;
  };
  auto normal_equations = [&](S a, S k, m2& JtJ, v2& Jtr) {
    JtJ.setZero();
    Jtr.setZero();
    for (std::size_t i = 0; i < n; ++i) {
      S const e = std::exp(-k * x[i]);
      v2 const J(e, -a * x[i] * e);  // ∂model/∂(h0, k)
      JtJ.noalias() += J * J.transpose();
      Jtr += J * (h[i] - a * e);
    }
  };
  S a = h0_start, k = 1 / x0_start, lambda = S(1e-3);
  S current = rss_at(a, k);
  m2 JtJ;
  v2 Jtr;
  std::size_t it = 0;
  bool converged = false;
  for (; it < 200 && !converged; ++it) {
    normal_equations(a, k, JtJ, Jtr);
    if (current == 0) {
      converged = true;
      break;
    }
    for (int tries = 0; tries < 60; ++tries) {
      m2 A = JtJ;
      A.diagonal() += lambda * JtJ.diagonal();
      S const d = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);  // > 0: A is JᵀJ with a positive diagonal added
      v2 const step((A(1, 1) * Jtr(0) - A(0, 1) * Jtr(1)) / d, (A(0, 0) * Jtr(1) - A(1, 0) * Jtr(0)) / d);
      S const na = a + step(0), nk = k + step(1);
      S const trial = std::isfinite(na) && std::isfinite(nk) ? rss_at(na, nk) : std::numeric_limits<S>::infinity();
      if (trial <= current) {
        bool const tiny = std::abs(step(0)) <= S(1e-12) * std::abs(a) + std::numeric_limits<S>::min() &&
                          std::abs(step(1)) <= S(1e-12) * std::abs(k) + std::numeric_limits<S>::min();
        a = na;
        k = nk;
        bool const flat = current - trial <= S(1e-15) * current;
        current = trial;
        lambda = std::max(lambda / 10, S(1e-12));
        converged = tiny || flat;
        break;
      }
      lambda *= 10;
      if (tries == 59) converged = true;  // no descent step at any damping: at the minimum to round-off
    }
  }
  if (!converged)
    throw numerical_error(
        polygrain::detail::concat("fit_exponential_nonlinear: no convergence in 200 iterations "
                                  "(h0 = ",
                                  a, ", x0 = ", 1 / k, ")"));
  if (k == 0) throw numerical_error("fit_exponential_nonlinear: the decay rate converged to 0 (x0 = infinity)");
  normal_equations(a, k, JtJ, Jtr);
  S const det = JtJ(0, 0) * JtJ(1, 1) - JtJ(0, 1) * JtJ(1, 0);
  if (!(det > S(1e-13) * JtJ(0, 0) * JtJ(1, 1)))
    throw numerical_error("fit_exponential_nonlinear: singular Jacobian at the minimum (x all equal?)");
  S const s2 = current / S(n - 2);
  m2 cov;
  cov << JtJ(1, 1), -JtJ(0, 1), -JtJ(1, 0), JtJ(0, 0);
  cov *= s2 / det;
  exponential_fit<S> e;
  e.h0 = a;
  e.x0 = 1 / k;
  S const dx0_dk = -1 / (k * k);
  e.se_h0 = std::sqrt(cov(0, 0));
  e.se_x0 = std::abs(dx0_dk) * std::sqrt(cov(1, 1));
  e.cov_h0_x0 = dx0_dk * cov(0, 1);
  e.rss = current;
  S mean = 0;
  for (auto v : h) mean += v / S(n);
  S tss = 0;
  for (auto v : h) tss += (v - mean) * (v - mean);
  e.r_squared = tss > 0 ? 1 - current / tss : S(1);
  e.n = n;
  e.iterations = it;
  return e;
}

/// The same, started from the log-linear fit (so every h must be > 0).
template <class S>
exponential_fit<S> fit_exponential_nonlinear(std::vector<S> const& x, std::vector<S> const& h) {
  auto const start = fit_exponential_log(x, h);
  return fit_exponential_nonlinear(x, h, start.h0, start.x0);
}

}  // namespace polygrain::analysis
