// SPDX-License-Identifier: MIT
// elastic_taylor_fits<S> and stress_dilatancy_fits<S>: the fits of docs/model.md §1.14 with the paper's coefficient
// names, thin wrappers over fit_linear / fit_quadratic of least_squares.hpp (Figs. 7–9 and 11).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "polygrain/analysis/least_squares.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::analysis {

/// E = E0 + E'(0)·a, ν = ν0 + ν'(0)·a + ν''(0)·a², α = α0 + α'(0)·a over the internal variable a = 1 − a0.
/// ν''(0) is the plain quadratic coefficient (the paper writes no 1/2 in front of it), so the second derivative
/// of the fitted ν is 2·nu2.
template <class S = double>
struct elastic_taylor_fits {
  S E0{}, E1{};           ///< E(0), E'(0)
  S nu0{}, nu1{}, nu2{};  ///< ν(0), ν'(0), ν''(0)
  S alpha0{}, alpha1{};   ///< α(0), α'(0)
  S se_E0{}, se_E1{}, se_nu0{}, se_nu1{}, se_nu2{}, se_alpha0{}, se_alpha1{};
  S r_squared_E{}, r_squared_nu{}, r_squared_alpha{};
  std::size_t n = 0;
  least_squares_fit<S> E_fit, nu_fit, alpha_fit;  ///< the full fits (covariances)

  /// Needs ≥ 3 states for the linear fits and ≥ 4 for ν; all vectors of the same length. Errors of fit_polynomial.
  static elastic_taylor_fits from(std::vector<S> const& a, std::vector<S> const& E, std::vector<S> const& nu,
                                  std::vector<S> const& alpha) {
    if (E.size() != a.size() || nu.size() != a.size() || alpha.size() != a.size())
      throw invalid_argument(polygrain::detail::concat("elastic_taylor_fits: ", a.size(), " values of a but ", E.size(),
                                                       " of E, ", nu.size(), " of nu, ", alpha.size(), " of alpha"));
    elastic_taylor_fits t;
    t.E_fit = fit_linear(a, E);
    t.nu_fit = fit_quadratic(a, nu);
    t.alpha_fit = fit_linear(a, alpha);
    t.E0 = t.E_fit.beta(0), t.E1 = t.E_fit.beta(1);
    t.se_E0 = t.E_fit.standard_error(0), t.se_E1 = t.E_fit.standard_error(1);
    t.nu0 = t.nu_fit.beta(0), t.nu1 = t.nu_fit.beta(1), t.nu2 = t.nu_fit.beta(2);
    t.se_nu0 = t.nu_fit.standard_error(0), t.se_nu1 = t.nu_fit.standard_error(1);
    t.se_nu2 = t.nu_fit.standard_error(2);
    t.alpha0 = t.alpha_fit.beta(0), t.alpha1 = t.alpha_fit.beta(1);
    t.se_alpha0 = t.alpha_fit.standard_error(0), t.se_alpha1 = t.alpha_fit.standard_error(1);
    t.r_squared_E = t.E_fit.r_squared;
    t.r_squared_nu = t.nu_fit.r_squared;
    t.r_squared_alpha = t.alpha_fit.r_squared;
    t.n = a.size();
    return t;
  }
};

/// φ = φ0 + φ'0·(q/p), ψ = ψ0 + ψ'0·(q/p) (yield and flow directions; any angle unit, degrees in the paper).
template <class S = double>
struct stress_dilatancy_fits {
  S phi0{}, phi1{}, psi0{}, psi1{};  ///< φ0, φ'0, ψ0, ψ'0
  S se_phi0{}, se_phi1{}, se_psi0{}, se_psi1{};
  S r_squared_phi{}, r_squared_psi{};
  std::size_t n = 0;
  least_squares_fit<S> phi_fit, psi_fit;

  /// Needs ≥ 3 states; all vectors of the same length. Errors of fit_linear.
  static stress_dilatancy_fits from(std::vector<S> const& q_over_p, std::vector<S> const& phi,
                                    std::vector<S> const& psi) {
    if (phi.size() != q_over_p.size() || psi.size() != q_over_p.size())
      throw invalid_argument(polygrain::detail::concat("stress_dilatancy_fits: ", q_over_p.size(),
                                                       " values of q/p but ", phi.size(), " of phi and ", psi.size(),
                                                       " of psi"));
    stress_dilatancy_fits t;
    t.phi_fit = fit_linear(q_over_p, phi);
    t.psi_fit = fit_linear(q_over_p, psi);
    t.phi0 = t.phi_fit.beta(0), t.phi1 = t.phi_fit.beta(1);
    t.se_phi0 = t.phi_fit.standard_error(0), t.se_phi1 = t.phi_fit.standard_error(1);
    t.psi0 = t.psi_fit.beta(0), t.psi1 = t.psi_fit.beta(1);
    t.se_psi0 = t.psi_fit.standard_error(0), t.se_psi1 = t.psi_fit.standard_error(1);
    t.r_squared_phi = t.phi_fit.r_squared;
    t.r_squared_psi = t.psi_fit.r_squared;
    t.n = q_over_p.size();
    return t;
  }

  /// q/p at which the fitted ψ equals `psi` (90° = the contractancy–dilatancy transition): (ψ − ψ0)/ψ'0.
  S q_over_p_at_psi(S psi) const { return (psi - psi0) / psi1; }
  /// Its standard error by the delta method, with the covariance of (ψ0, ψ'0).
  S q_over_p_at_psi_se(S psi) const {
    S const g = q_over_p_at_psi(psi);
    auto const& c = psi_fit.covariance;
    S const var = (c(0, 0) + 2 * g * c(0, 1) + g * g * c(1, 1)) / (psi1 * psi1);
    return std::sqrt(var > 0 ? var : S(0));
  }
};

}  // namespace polygrain::analysis
