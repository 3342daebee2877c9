// SPDX-License-Identifier: MIT
// plastic_response<S>: yield direction φ, flow direction ψ and plastic modulus h of a stress state from its
// plastic envelope dε^p(θ) (docs/model.md §1.12, §5.7) by raw argmax, parabolic argmax and truncated-cosine fit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "polygrain/analysis/probe_response.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::analysis {

/// Model (§1.12): dε^p(θ) = (|dσ|/h) ⟨cos(θ − φ)⟩ ψ̂,  ψ̂ = (cos ψ, sin ψ) in (de, dγ),  ⟨x⟩ = max(x, 0).
/// Angles in degrees: φ in [0, 360) (a stress-space direction, like θ), ψ in (−180°, 180°] (atan2(dγ^p, de^p));
/// h in the units of |dσ|. All profiles use y_k = dε^p_k/|dσ_k|, so probes of different |dσ| mix correctly.
template <class S = double>
struct plastic_response {
  struct extraction {
    S phi{};  ///< yield direction φ, degrees in [0, 360)
    S psi{};  ///< flow direction ψ, degrees in (−180, 180]
    S h{};    ///< plastic modulus: 1/h = |dε^p(φ)|/|dσ|
    /// Standard errors (degrees, degrees, units of h) from the least-squares covariance; NaN for the argmaxes.
    S phi_error = std::numeric_limits<S>::quiet_NaN();
    S psi_error = std::numeric_limits<S>::quiet_NaN();
    S h_error = std::numeric_limits<S>::quiet_NaN();
  };

  std::size_t directions = 0;
  extraction raw;                  ///< the probe of largest |dε^p|/|dσ|: φ = its θ, ψ and h from its dε^p
  extraction interpolated;         ///< parabola through that probe and its two circular neighbours (any spacing)
  extraction fit;                  ///< least squares of the truncated-cosine model over (h, φ, ψ) — the default
  S fit_residual{};                ///< √(Σ_k |y_k − model_k|² / Σ_k |y_k|²)
  std::size_t fit_iterations = 0;  ///< accepted Levenberg–Marquardt steps

  /// Profiles with the fit's (φ, ψ, h), one entry per probe in input order (Fig. 10):
  std::vector<S> theta_minus_phi;  ///< the collapse variable θ − φ, degrees in (−180, 180]
  std::vector<S> kappa1;           ///< κ1 = h dε^p·ψ̂ /|dσ|, model ⟨cos(θ − φ)⟩
  std::vector<S> kappa2;           ///< κ2 = h dε^p·ψ̂⊥/|dσ|, ψ̂⊥ = (−sin ψ, cos ψ), model 0
  S kappa1_rms_misfit{};           ///< RMS_k(κ1 − ⟨cos(θ − φ)⟩)
  S kappa2_rms{};                  ///< RMS_k(κ2)
};

/// (κ1, κ2) of one probe for a given extraction: h·(dε^p·ψ̂, dε^p·ψ̂⊥)/|dσ|. The paper writes κ = h dε^p·ψ̂ for a
/// unit |dσ|; dividing by |dσ| makes κ1 = ⟨cos(θ − φ)⟩ exactly on the model.
template <class S>
vec2<S> plastic_kappa(probe_response<S> const& probe, typename plastic_response<S>::extraction const& e) {
  S const psi = e.psi * detail::probe_pi<S>() / 180;
  S const c = std::cos(psi), s = std::sin(psi), f = e.h / probe.magnitude;
  return vec2<S>(f * (probe.plastic.de * c + probe.plastic.dgamma * s),
                 f * (-probe.plastic.de * s + probe.plastic.dgamma * c));
}

namespace detail {

/// Residuals r_k = c_k w − y_k (2 per probe) and their Jacobian in (w1, w2, φ [rad]).
template <class S>
S plastic_residuals(std::vector<S> const& theta, std::vector<vec2<S>> const& y, vec2<S> const& w, S phi,
                    Eigen::Matrix<S, 3, 3>* jtj, Eigen::Matrix<S, 3, 1>* jtr) {
  S rss = 0;
  if (jtj) jtj->setZero();
  if (jtr) jtr->setZero();
  for (std::size_t k = 0; k < theta.size(); ++k) {
    S const co = std::cos(theta[k] - phi);
    S const c = co > 0 ? co : S(0);
    S const dc = co > 0 ? std::sin(theta[k] - phi) : S(0);  // ∂⟨cos(θ − φ)⟩/∂φ
    vec2<S> const r = c * w - y[k];
    rss += r.squaredNorm();
    if (jtj) {
      Eigen::Matrix<S, 2, 3> J;
      J << c, 0, w(0) * dc, 0, c, w(1) * dc;
      jtj->noalias() += J.transpose() * J;
      jtr->noalias() += J.transpose() * r;
    }
  }
  return rss;
}

/// w = argmin_w Σ |c_k w − y_k|² at fixed φ: Σ c_k y_k / Σ c_k².
template <class S>
vec2<S> plastic_best_w(std::vector<S> const& theta, std::vector<vec2<S>> const& y, S phi) {
  vec2<S> num = vec2<S>::Zero();
  S den = 0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    S const co = std::cos(theta[k] - phi);
    if (co <= 0) continue;
    num += co * y[k];
    den += co * co;
  }
  return den > 0 ? vec2<S>(num / den) : vec2<S>::Zero();
}

}  // namespace detail

/// All three extractions from N ≥ 3 probes at distinct directions (any spacing and order; equally spaced is
/// what the paper uses). The fit minimises Σ_k |y_k − ⟨cos(θ_k − φ)⟩ w|² over w = ψ̂/h (a free 2-vector, linear)
/// and φ — the same model as (h, φ, ψ), without the polar singularity — by Levenberg–Marquardt started at the
/// interpolated argmax with w its linear optimum; h = 1/|w|, ψ = atan2(w2, w1). Standard errors: covariance
/// σ²(JᵀJ)⁻¹ with σ² = RSS/(2N − 3), mapped to (h, ψ) by the delta method; NaN if JᵀJ is singular (e.g. a single
/// probe inside the cosine's support). The cosine's kinks at θ − φ = ±90° make the fit non-smooth there; the
/// one-sided derivative 0 is used.
/// Throws invalid_argument for N < 3, a non-finite value, |dσ| ≤ 0 or two probes at the same direction;
/// numerical_error if every dε^p is zero.
template <class S>
plastic_response<S> plastic_from_envelope(std::vector<probe_response<S>> const& probes) {
  using v2 = vec2<S>;
  std::size_t const n = probes.size();
  if (n < 3)
    throw invalid_argument(polygrain::detail::concat(
        "plastic_from_envelope: need N >= 3 probe directions (3 fit parameters and a 3-point argmax), got N = ", n));
  S const pi = detail::probe_pi<S>(), rad = pi / 180;
  std::vector<S> theta(n);
  std::vector<v2> y(n);
  std::vector<S> m(n);
  for (std::size_t k = 0; k < n; ++k) {
    auto const& p = probes[k];
    if (!std::isfinite(p.theta_degrees) || !std::isfinite(p.plastic.de) || !std::isfinite(p.plastic.dgamma) ||
        !std::isfinite(p.magnitude) || !(p.magnitude > 0))
      throw invalid_argument(polygrain::detail::concat(
          "plastic_from_envelope: probe ", k, " must have finite θ, de^p, dγ^p and |dσ| > 0, got θ = ", p.theta_degrees,
          ", de^p = ", p.plastic.de, ", dγ^p = ", p.plastic.dgamma, ", |dσ| = ", p.magnitude));
    theta[k] = detail::probe_wrap_360(p.theta_degrees) * rad;
    y[k] = v2(p.plastic.de, p.plastic.dgamma) / p.magnitude;
    m[k] = y[k].norm();
  }
  auto const order = detail::probe_order_by_angle(probes);
  for (std::size_t k = 0; k < n; ++k) {
    S const a = detail::probe_wrap_360(probes[order[k]].theta_degrees);
    S const b = k + 1 < n ? detail::probe_wrap_360(probes[order[k + 1]].theta_degrees)
                          : detail::probe_wrap_360(probes[order[0]].theta_degrees) + 360;
    if (!(b > a))
      throw invalid_argument(polygrain::detail::concat("plastic_from_envelope: probes ", order[k], " and ",
                                                       order[(k + 1) % n], " have the same direction θ = ", a, "°"));
  }

  plastic_response<S> r;
  r.directions = n;
  // Raw argmax (over the sorted circle; the first of equal maxima).
  std::size_t j = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (m[order[k]] > m[order[j]]) j = k;
  std::size_t const top = order[j];
  S const m_max = m[top];
  if (!(m_max > 0))
    throw numerical_error("plastic_from_envelope: every plastic strain is zero; no yield direction to find");
  r.raw.phi = detail::probe_wrap_360(probes[top].theta_degrees);
  r.raw.psi = detail::probe_atan2_degrees(y[top](1), y[top](0));
  r.raw.h = 1 / m_max;

  // Parabolic argmax through the circular neighbours, in local coordinates t = θ − θ_top (degrees).
  r.interpolated = r.raw;
  {
    std::size_t const lo = order[(j + n - 1) % n], hi = order[(j + 1) % n];
    S const t0 = probes[top].theta_degrees;
    S const tm = detail::probe_wrap_360(probes[lo].theta_degrees - t0) - 360;  // in [−360, 0)
    S const tp = detail::probe_wrap_360(probes[hi].theta_degrees - t0);        // in (0, 360)
    S const fm = m[lo] - m_max, fp = m[hi] - m_max;
    S const D = tm * tp * (tm - tp);
    S const a = (fm * tp - fp * tm) / D;
    S const b = (fp * tm * tm - fm * tp * tp) / D;
    if (a < 0 && tm < 0 && tp > 0) {
      S const t = std::clamp(-b / (2 * a), tm, tp);
      S const Lm = t * (t - tp) / (tm * (tm - tp)), L0 = (t - tm) * (t - tp) / (tm * tp),
              Lp = t * (t - tm) / (tp * (tp - tm));
      v2 const yi = Lm * y[lo] + L0 * y[top] + Lp * y[hi];
      S const mi = m_max + b * t + a * t * t;
      r.interpolated.phi = detail::probe_wrap_360(t0 + t);
      r.interpolated.psi = detail::probe_atan2_degrees(yi(1), yi(0));
      r.interpolated.h = 1 / mi;
    }
  }

  // Truncated-cosine fit, on data scaled by 1/m_max so that the parameters are O(1).
  std::vector<v2> ys(n);
  for (std::size_t k = 0; k < n; ++k) ys[k] = y[k] / m_max;
  S phi = r.interpolated.phi * rad;
  v2 w = detail::plastic_best_w(theta, ys, phi);
  Eigen::Matrix<S, 3, 3> jtj;
  Eigen::Matrix<S, 3, 1> jtr;
  S rss = detail::plastic_residuals<S>(theta, ys, w, phi, &jtj, &jtr);
  S lambda = S(1e-3);
  S const eps = std::numeric_limits<S>::epsilon();
  for (int iter = 0; iter < 200 && rss > 0; ++iter) {
    Eigen::Matrix<S, 3, 3> M = jtj;
    for (int i = 0; i < 3; ++i) M(i, i) += lambda * (jtj(i, i) > 0 ? jtj(i, i) : S(1));
    Eigen::Matrix<S, 3, 1> const step = M.fullPivLu().solve(-jtr);
    if (!step.allFinite()) break;
    v2 const w_new = w + step.template head<2>();
    S const phi_new = phi + step(2);
    S const rss_new = detail::plastic_residuals<S>(theta, ys, w_new, phi_new, nullptr, nullptr);
    S const size = std::max(step.template head<2>().norm() / std::max(w.norm(), eps), std::abs(step(2)));
    if (rss_new <= rss) {
      bool const done = size < 64 * eps || rss - rss_new <= 4 * eps * rss;
      w = w_new;
      phi = phi_new;
      rss = detail::plastic_residuals<S>(theta, ys, w, phi, &jtj, &jtr);
      ++r.fit_iterations;
      lambda = std::max(lambda / 10, S(1e-15));
      if (done) break;
    } else {
      lambda *= 10;
      if (lambda > S(1e12) || size < 64 * eps) break;
    }
  }
  S ynorm2 = 0;
  for (auto const& v : ys) ynorm2 += v.squaredNorm();
  r.fit_residual = std::sqrt(rss / ynorm2);

  S const u = w.norm();  // 1/h in the scaled units
  if (!(u > 0)) throw numerical_error("plastic_from_envelope: the truncated-cosine fit collapsed to dε^p = 0");
  r.fit.phi = detail::probe_wrap_360(phi / rad);
  r.fit.psi = detail::probe_atan2_degrees(w(1), w(0));
  r.fit.h = 1 / (u * m_max);
  {
    Eigen::Matrix<S, 3, 3> cov;
    bool invertible = false;
    S det = 0;
    jtj.computeInverseAndDetWithCheck(cov, det, invertible, S(0));
    S const scale = jtj.diagonal().prod();
    if (invertible && det > S(1e-13) * scale) {
      cov *= rss / static_cast<S>(2 * n - 3);
      Eigen::Matrix<S, 3, 1> const gh(-w(0) / (u * u * u) / m_max, -w(1) / (u * u * u) / m_max, 0);
      Eigen::Matrix<S, 3, 1> const gpsi(-w(1) / (u * u), w(0) / (u * u), 0);
      r.fit.h_error = std::sqrt(gh.dot(cov * gh));
      r.fit.psi_error = std::sqrt(gpsi.dot(cov * gpsi)) / rad;
      r.fit.phi_error = std::sqrt(cov(2, 2)) / rad;
    }
  }

  // κ profiles with the fitted extraction.
  r.theta_minus_phi.resize(n);
  r.kappa1.resize(n);
  r.kappa2.resize(n);
  S mis2 = 0, k22 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    S const t = detail::probe_wrap_180(probes[k].theta_degrees - r.fit.phi);
    v2 const kap = plastic_kappa(probes[k], r.fit);
    S const model = std::max(std::cos(t * rad), S(0));
    r.theta_minus_phi[k] = t;
    r.kappa1[k] = kap(0);
    r.kappa2[k] = kap(1);
    mis2 += (kap(0) - model) * (kap(0) - model);
    k22 += kap(1) * kap(1);
  }
  r.kappa1_rms_misfit = std::sqrt(mis2 / static_cast<S>(n));
  r.kappa2_rms = std::sqrt(k22 / static_cast<S>(n));
  return r;
}

}  // namespace polygrain::analysis
