// SPDX-License-Identifier: MIT
// elastic_response<S>: the anisotropic plane-strain elastic constants E, ν, α (and K, G) of a stress state from
// its elastic envelope dε^e(θ) (docs/model.md §1.11, §5.4): by the discrete Fourier sums of R(θ) or by least squares.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "polygrain/analysis/probe_response.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::analysis {

/// The result of either extraction. Model (Eq. hooke2, compression-positive strains):
///   [de^e; dγ^e] = C [dp; dq],   C = (2/E) [[1−ν, −α], [−α, 1+ν]],
/// so that K = E/[2(1−ν)] = 1/C(0,0) relates dp to de^e and G = E/[2(1+ν)] = 1/C(1,1) relates dq to dγ^e.
/// α > 0: the lateral axis (x̂2) is the more compliant one.
template <class S = double>
struct elastic_response {
  enum class method { fourier, least_squares };

  method source = method::fourier;
  std::size_t directions = 0;  ///< number of probes used
  S E{}, nu{}, alpha{};        ///< Young's modulus (units of |dσ|), Poisson ratio, anisotropy
  S K{}, G{};                  ///< E/[2(1−ν)], E/[2(1+ν)]
  /// Standard errors from the least-squares covariance (delta method); NaN for the Fourier form.
  S E_error = std::numeric_limits<S>::quiet_NaN();
  S nu_error = std::numeric_limits<S>::quiet_NaN();
  S alpha_error = std::numeric_limits<S>::quiet_NaN();
  /// (dp, dq) → (de^e, dγ^e). Fourier: the symmetric C(E, ν, α) above; least squares: the 4 fitted entries.
  Eigen::Matrix<S, 2, 2> compliance = Eigen::Matrix<S, 2, 2>::Zero();
  /// (C(0,1) − C(1,0))/(C(0,0) + C(1,1)): on the scale of α = −(C(0,1) + C(1,0))/(C(0,0) + C(1,1)); zero for an
  /// elastic (symmetric) compliance — a check of the model. 0 (and error NaN) for the Fourier form.
  S asymmetry{};
  S asymmetry_error = std::numeric_limits<S>::quiet_NaN();
  /// √(Σ_k |dε^e_k − C dσ_k|² / Σ_k |dε^e_k|²), with the symmetric C(E, ν, α) for the Fourier form and the
  /// fitted C for least squares.
  S strain_residual{};
  /// RMS_k(R_k − R_model(θ_k)) / mean_k(R_k), R_model from C(E, ν, α). On an equally spaced grid this is the
  /// harmonic content of R(θ) beyond the 2nd harmonic (docs/model.md §5.3 asks for < 5 %).
  S R_residual{};

  /// C(E, ν, α) of Eq. hooke2.
  static Eigen::Matrix<S, 2, 2> hooke_compliance(S E, S nu, S alpha) {
    Eigen::Matrix<S, 2, 2> c;
    c << 1 - nu, -alpha, -alpha, 1 + nu;
    return (2 / E) * c;
  }
};

/// R(θ) = (dp·de^e + dq·dγ^e)/|dσ|² = (2/E)[1 − ν cos2θ − α sin2θ] for one probe (|dσ| = probe.magnitude).
template <class S>
S directional_compliance(probe_response<S> const& probe) {
  return (probe.dp * probe.elastic.de + probe.dq * probe.elastic.dgamma) / (probe.magnitude * probe.magnitude);
}

namespace detail {

template <class S>
void elastic_check_probe(char const* who, probe_response<S> const& p, std::size_t k) {
  if (!std::isfinite(p.theta_degrees) || !std::isfinite(p.dp) || !std::isfinite(p.dq) || !std::isfinite(p.elastic.de) ||
      !std::isfinite(p.elastic.dgamma) || !std::isfinite(p.magnitude) || !(p.magnitude > 0))
    throw invalid_argument(polygrain::detail::concat(
        who, ": probe ", k, " must have finite θ, dp, dq, de^e, dγ^e and |dσ| > 0, got θ = ", p.theta_degrees,
        ", dp = ", p.dp, ", dq = ", p.dq, ", de^e = ", p.elastic.de, ", dγ^e = ", p.elastic.dgamma,
        ", |dσ| = ", p.magnitude));
}

template <class S>
void elastic_finish(elastic_response<S>& r, std::vector<probe_response<S>> const& probes) {
  r.K = r.E / (2 * (1 - r.nu));
  r.G = r.E / (2 * (1 + r.nu));
  Eigen::Matrix<S, 2, 2> const model = elastic_response<S>::hooke_compliance(r.E, r.nu, r.alpha);
  S res2 = 0, norm2 = 0, rres2 = 0, rsum = 0;
  for (auto const& p : probes) {
    Eigen::Matrix<S, 2, 1> const ds(p.dp, p.dq), de(p.elastic.de, p.elastic.dgamma);
    res2 += (de - r.compliance * ds).squaredNorm();
    norm2 += de.squaredNorm();
    S const R = directional_compliance(p);
    S const Rm = ds.dot(model * ds) / (p.magnitude * p.magnitude);
    rres2 += (R - Rm) * (R - Rm);
    rsum += R;
  }
  S const n = static_cast<S>(probes.size());
  r.strain_residual = norm2 > 0 ? std::sqrt(res2 / norm2) : S(0);
  r.R_residual = std::sqrt(rres2 / n) / (rsum / n);
}

}  // namespace detail

/// The discrete Fourier sums of §1.11 over N ≥ 5 probes at equally spaced θ (any start, any order):
///   1/E = (1/2N) Σ R_k,   ν = −(E/N) Σ R_k cos2θ_k,   α = −(E/N) Σ R_k sin2θ_k.
/// Exact for a linear response because Σ_k e^{i m θ_k} = 0 for m = 2, 4 when N ≥ 5 (N = 4 aliases cos4θ onto
/// the constant and cannot see α at all). The sums use θ, so θ must agree with the direction of (dp, dq) and
/// |dσ| with hypot(dp, dq); use the least-squares form for measured, irregular increments.
/// Throws invalid_argument for N < 5, a bad probe, a spacing error or a (dp, dq) inconsistent with θ and |dσ|
/// beyond `tolerance_degrees` (relative tolerance on |dσ|: the same angle in radians); numerical_error if
/// Σ R_k ≤ 0 (no positive compliance to invert).
template <class S>
elastic_response<S> elastic_from_fourier(std::vector<probe_response<S>> const& probes, S tolerance_degrees = S(1e-6)) {
  std::size_t const n = probes.size();
  if (n < 5)
    throw invalid_argument(polygrain::detail::concat(
        "elastic_from_fourier: the Fourier sums need N >= 5 equally spaced directions, got N = ", n));
  for (std::size_t k = 0; k < n; ++k) {
    auto const& p = probes[k];
    detail::elastic_check_probe("elastic_from_fourier", p, k);
    S const dir = detail::probe_atan2_degrees(p.dq, p.dp);
    S const rel = std::abs(std::hypot(p.dp, p.dq) - p.magnitude) / p.magnitude;
    if (std::abs(detail::probe_wrap_180(dir - p.theta_degrees)) > tolerance_degrees ||
        rel > tolerance_degrees * detail::probe_pi<S>() / 180)
      throw invalid_argument(polygrain::detail::concat(
          "elastic_from_fourier: probe ", k, " has θ = ", p.theta_degrees, "° and |dσ| = ", p.magnitude,
          " but (dp, dq) = (", p.dp, ", ", p.dq, ") points at ", dir, "° with length ", std::hypot(p.dp, p.dq),
          "; use elastic_from_least_squares for increments off the nominal directions"));
  }
  auto const order = detail::probe_order_by_angle(probes);
  S const step = S(360) / static_cast<S>(n);
  for (std::size_t k = 0; k < n; ++k) {
    S const a = detail::probe_wrap_360(probes[order[k]].theta_degrees);
    S const b = k + 1 < n ? detail::probe_wrap_360(probes[order[k + 1]].theta_degrees)
                          : detail::probe_wrap_360(probes[order[0]].theta_degrees) + 360;
    if (std::abs((b - a) - step) > tolerance_degrees)
      throw invalid_argument(polygrain::detail::concat(
          "elastic_from_fourier: the directions must be equally spaced by 360°/N = ", step, "°, but θ = ", a,
          "° is followed by θ = ", b, "° (gap ", b - a, "°); use elastic_from_least_squares for irregular grids"));
  }
  S sum = 0, sum_c = 0, sum_s = 0;
  for (auto const& p : probes) {
    S const R = directional_compliance(p);
    S const t2 = 2 * p.theta_degrees * detail::probe_pi<S>() / 180;
    sum += R;
    sum_c += R * std::cos(t2);
    sum_s += R * std::sin(t2);
  }
  if (!(sum > 0) || !std::isfinite(sum))
    throw numerical_error(polygrain::detail::concat(
        "elastic_from_fourier: Σ R_k = ", sum, " is not > 0: the elastic strains do not give a positive compliance"));
  elastic_response<S> r;
  r.source = elastic_response<S>::method::fourier;
  r.directions = n;
  S const nn = static_cast<S>(n);
  r.E = 2 * nn / sum;
  r.nu = -(r.E / nn) * sum_c;
  r.alpha = -(r.E / nn) * sum_s;
  r.compliance = elastic_response<S>::hooke_compliance(r.E, r.nu, r.alpha);
  r.asymmetry = 0;
  detail::elastic_finish(r, probes);
  return r;
}

/// Least-squares fit of the full 2×2 compliance C (4 free entries) in [de^e; dγ^e] = C [dp; dq] over any set of
/// N ≥ 3 probes whose (dp, dq) are not all collinear (θ and |dσ| are not used: the measured (dp, dq) are).
/// Each row of C is an ordinary least-squares fit with its own residual variance RSS_i/(N − 2); E, ν, α come
/// from the symmetric part, E = 4/(C00 + C11), ν = (C11 − C00)/(C00 + C11), α = −(C01 + C10)/(C00 + C11), and
/// their standard errors from the covariance of C by the delta method (first order: valid when the errors are
/// small against the values; with few directions use Student's t with N − 2 degrees of freedom).
/// Throws invalid_argument for N < 3 or a bad probe; numerical_error for collinear increments or
/// C00 + C11 ≤ 0.
template <class S>
elastic_response<S> elastic_from_least_squares(std::vector<probe_response<S>> const& probes) {
  std::size_t const n = probes.size();
  if (n < 3)
    throw invalid_argument(polygrain::detail::concat(
        "elastic_from_least_squares: need N >= 3 probes (4 entries from 2N equations, N − 2 > 0 degrees of "
        "freedom per row for the errors), got N = ",
        n));
  using m2 = Eigen::Matrix<S, 2, 2>;
  using v2 = Eigen::Matrix<S, 2, 1>;
  m2 A = m2::Zero(), B = m2::Zero();  // A = XᵀX, B(i, :) = (Xᵀ y_i)ᵀ
  for (std::size_t k = 0; k < n; ++k) {
    auto const& p = probes[k];
    detail::elastic_check_probe("elastic_from_least_squares", p, k);
    v2 const x(p.dp, p.dq), y(p.elastic.de, p.elastic.dgamma);
    A.noalias() += x * x.transpose();
    B.noalias() += y * x.transpose();
  }
  S const det = A.determinant(), tr = A.trace();
  if (!(det > S(1e-12) * tr * tr))
    throw numerical_error(polygrain::detail::concat("elastic_from_least_squares: the ", n,
                                                    " stress increments are (nearly) collinear (det(XᵀX)/tr² = ",
                                                    det / (tr * tr), "); need at least two independent directions"));
  m2 const Ainv = A.inverse();
  m2 const C = B * Ainv;  // row i of C: A⁻¹ Xᵀ y_i (A symmetric)
  S rss[2] = {0, 0};
  for (auto const& p : probes) {
    v2 const x(p.dp, p.dq), y(p.elastic.de, p.elastic.dgamma);
    v2 const e = y - C * x;
    rss[0] += e(0) * e(0);
    rss[1] += e(1) * e(1);
  }
  S const dof = static_cast<S>(n - 2);
  // Covariance of c = (C00, C01, C10, C11): block-diagonal, σ_i² A⁻¹ per row.
  Eigen::Matrix<S, 4, 4> cov = Eigen::Matrix<S, 4, 4>::Zero();
  cov.template block<2, 2>(0, 0) = (rss[0] / dof) * Ainv;
  cov.template block<2, 2>(2, 2) = (rss[1] / dof) * Ainv;

  S const T = C(0, 0) + C(1, 1);
  if (!(T > 0) || !std::isfinite(T))
    throw numerical_error(polygrain::detail::concat(
        "elastic_from_least_squares: trace of the fitted compliance C00 + C11 = ", T, " is not > 0"));
  S const sym = C(0, 1) + C(1, 0), asym = C(0, 1) - C(1, 0), T2 = T * T;
  elastic_response<S> r;
  r.source = elastic_response<S>::method::least_squares;
  r.directions = n;
  r.compliance = C;
  r.E = 4 / T;
  r.nu = (C(1, 1) - C(0, 0)) / T;
  r.alpha = -sym / T;
  r.asymmetry = asym / T;
  auto const se = [&](Eigen::Matrix<S, 4, 1> const& g) { return std::sqrt(g.dot(cov * g)); };
  Eigen::Matrix<S, 4, 1> g;
  g << -4 / T2, 0, 0, -4 / T2;
  r.E_error = se(g);
  g << -2 * C(1, 1) / T2, 0, 0, 2 * C(0, 0) / T2;
  r.nu_error = se(g);
  g << sym / T2, -1 / T, -1 / T, sym / T2;
  r.alpha_error = se(g);
  g << -asym / T2, 1 / T, -1 / T, -asym / T2;
  r.asymmetry_error = se(g);
  detail::elastic_finish(r, probes);
  return r;
}

}  // namespace polygrain::analysis
