// SPDX-License-Identifier: MIT
// fabric<S>: the branch-vector orientation distribution Ω(ϕ) = (N0/2π)[a0 + a1 cos2ϕ + a2 cos4ϕ] of the interior
// bodies and its sliding part Ω^s (c0, c1, c2), with standard errors, the fit residual and the rose histogram
// (docs/model.md §1.13). Counting convention of contact_statistics: one branch vector per interior end of a contact.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/engine/contact_record.hpp"

namespace polygrain::analysis {

/// Angular span of a rose histogram. full_turn: ϕ = atan2(b2, b1) in [0°, 360°), every branch vector at its own
/// angle. half_turn: ϕ mod 180° in [0°, 180°); the two branch vectors of a contact point (almost) opposite ways,
/// ϕ and ϕ + 180°, and fall into the same bin. Both are normalised to estimate the same Ω(ϕ).
enum class rose_range { half_turn, full_turn };

template <class S = double>
struct fabric {
  static constexpr S pi = S(3.14159265358979323846264338327950288);

  // ---- counts (contact_statistics' convention)
  S N0{};                                  ///< the normalisation passed in (targets: N at q = 0 on the same sample)
  std::size_t counted_bodies = 0;          ///< Np: bodies not on the contour
  std::size_t counted_contacts = 0;        ///< contacts with at least one counted end (the statistical units)
  std::size_t branch_vectors = 0;          ///< counted ends = N·Np
  std::size_t sliding_branch_vectors = 0;  ///< counted ends of sliding contacts = N_s·Np

  // ---- Ω(ϕ): a_m = (2/(N0 Np)) Σ_b cos(2mϕ_b) (a0 without the 2), b_m the same with sin(2mϕ_b)
  S a0{}, a1{}, a2{};  ///< a0 = N/N0
  S b1{}, b2{};        ///< sin2ϕ, sin4ϕ coefficients: ≈ 0 when the fabric is coaxial with x̂1, x̂2
  // ---- Ω^s(ϕ): the same sums over the sliding branch vectors only, still divided by N0 Np
  S c0{}, c1{}, c2{};
  S d1{}, d2{};  ///< sin2ϕ, sin4ϕ coefficients of Ω^s

  /// Standard errors, treating the M counted contacts as independent units (each contributes the sum s_c over
  /// its counted ends, so the two nearly opposite ends of an interior contact, with the same cos2ϕ, are not taken
  /// as independent) and M as fixed: SE = factor·√(M/(M−1) Σ_c (s_c − s̄)²), factor = 2/(N0 Np) (1/(N0 Np) for
  /// a0, c0). se_a0 is then 0 when every contact has the same number of counted ends. NaN when M < 2.
  S se_a0{}, se_a1{}, se_a2{}, se_b1{}, se_b2{};
  S se_c0{}, se_c1{}, se_c2{}, se_d1{}, se_d2{};

  // ---- how well the 3-term form a0, a1, a2 describes the data (the b terms are not used)
  std::size_t residual_bins = 0;  ///< k: bins of the half-turn histogram the residual is taken over
  /// RMS over the k half-turn bins of (histogram − bin average of the 3-term Ω), per radian like Ω.
  S fit_rms{};
  /// RMS the histogram would scatter by counting noise alone (contacts as Poisson units, estimated from the
  /// observed counts): fit_rms/noise_rms ≈ 1 when the 3-term form fits to within noise, ≫ 1 when it does not.
  S noise_rms{};

  // ---- orientation of the sliding branch vectors (the "38°" of Fig. 12)
  /// Mean over the counted (resp. sliding counted) branch vectors of ϕ_fold = atan2(|b2|, |b1|) in [0°, 90°],
  /// the angle between the branch vector's axis and x̂1 (= min(ϕ mod 180°, 180° − ϕ mod 180°)). NaN if none.
  S mean_folded_deg{};
  S sliding_mean_folded_deg{};

  /// N = a0·N0 = branch vectors per counted body.
  S coordination() const noexcept { return counted_bodies == 0 ? S(0) : S(branch_vectors) / S(counted_bodies); }
  /// n_s = N_s/N = c0/a0 (as contact_statistics::sliding_fraction); 0 when there are no branch vectors.
  S sliding_fraction() const noexcept {
    return branch_vectors == 0 ? S(0) : S(sliding_branch_vectors) / S(branch_vectors);
  }
  /// The internal variable a = (N0 − N)/N0 = 1 − a0.
  S anisotropy_variable() const noexcept { return 1 - a0; }

  /// Ω(ϕ) = (N0/2π)[a0 + a1 cos2ϕ + a2 cos4ϕ], ϕ in degrees from x̂1; a density per radian with ∫₀^{2π} Ω = N.
  S omega(S phi_deg) const { return series(phi_deg, a0, a1, a2); }
  /// Ω^s(ϕ) with c0, c1, c2.
  S omega_sliding(S phi_deg) const { return series(phi_deg, c0, c1, c2); }

  /// ϕ_fold of one branch vector, degrees in [0°, 90°].
  static S folded_angle_deg(vec2<S> const& b) { return std::atan2(std::abs(b.y()), std::abs(b.x())) * 180 / pi; }

  /// Fabric of the bodies not flagged in `on_contour` (any indexable container of values convertible to bool;
  /// every body index in `records` must be < its size). N0 > 0 normalises every coefficient; `bins` (≥ 1) is
  /// the number of half-turn bins of the residual. Throws invalid_argument when no body is counted, for a bad
  /// N0 or body index, or for a counted branch vector that is zero or not finite (its angle is undefined).
  template <class Flags>
  static fabric from_records(std::vector<engine::contact_record<S>> const& records, Flags const& on_contour, S N0,
                             std::size_t bins = 36) {
    if (!(N0 > 0) || !std::isfinite(N0))
      throw invalid_argument(polygrain::detail::concat("fabric: N0 must be finite and > 0, got ", N0));
    if (bins == 0) throw invalid_argument("fabric: the residual needs at least 1 bin, got 0");
    fabric f;
    f.N0 = N0;
    f.counted_bodies = count_bodies(on_contour);
    if (f.counted_bodies == 0)
      throw invalid_argument(polygrain::detail::concat("fabric: no body is counted (all ", on_contour.size(),
                                                       " are flagged on the contour)"));
    // Per contact: the 10 sums s_c (5 harmonics × {all, sliding}); Σ_c s_c and Σ_c s_c² give mean and SE.
    S sum[10] = {}, sum2[10] = {};
    S fold_sum = 0, fold_sum_sliding = 0;
    S const width = pi / S(bins);
    std::vector<S> counts(bins, S(0)), cluster2(bins, S(0));
    for (auto const& rec : records) {
      S s[10] = {};
      std::size_t bin_of[2] = {bins, bins};
      int ends = 0;
      for_counted_ends(rec, on_contour, [&](vec2<S> const& b) {
        S const r = std::hypot(b.x(), b.y()), c = b.x() / r, sn = b.y() / r;
        S const c2 = c * c - sn * sn, s2 = 2 * c * sn;
        S const h[5] = {1, c2, c2 * c2 - s2 * s2, s2, 2 * c2 * s2};  // 1, cos2ϕ, cos4ϕ, sin2ϕ, sin4ϕ
        for (int m = 0; m < 5; ++m) {
          s[m] += h[m];
          if (rec.force.sliding) s[5 + m] += h[m];
        }
        S const fold = folded_angle_deg(b);
        fold_sum += fold;
        if (rec.force.sliding) fold_sum_sliding += fold;
        ++f.branch_vectors;
        if (rec.force.sliding) ++f.sliding_branch_vectors;
        bin_of[ends++] = half_turn_bin(b, bins);
      });
      if (ends == 0) continue;
      ++f.counted_contacts;
      for (int m = 0; m < 10; ++m) {
        sum[m] += s[m];
        sum2[m] += s[m] * s[m];
      }
      // A contact puts 1 or 2 ends into a bin; for the Poisson-cluster noise estimate add (ends in bin)².
      if (ends == 2 && bin_of[0] == bin_of[1]) {
        counts[bin_of[0]] += 2;
        cluster2[bin_of[0]] += 4;
      } else {
        for (int e = 0; e < ends; ++e) {
          counts[bin_of[e]] += 1;
          cluster2[bin_of[e]] += 1;
        }
      }
    }
    S const norm = 1 / (N0 * S(f.counted_bodies));
    S coef[10], se[10];
    S const M = S(f.counted_contacts);
    for (int m = 0; m < 10; ++m) {
      S const factor = (m % 5 == 0 ? 1 : 2) * norm;
      coef[m] = factor * sum[m];
      if (f.counted_contacts < 2) {
        se[m] = std::numeric_limits<S>::quiet_NaN();
      } else {
        S const ss = std::max(S(0), sum2[m] - sum[m] * sum[m] / M);  // Σ (s_c − s̄)²
        se[m] = factor * std::sqrt(M / (M - 1) * ss);
      }
    }
    f.a0 = coef[0], f.a1 = coef[1], f.a2 = coef[2], f.b1 = coef[3], f.b2 = coef[4];
    f.c0 = coef[5], f.c1 = coef[6], f.c2 = coef[7], f.d1 = coef[8], f.d2 = coef[9];
    f.se_a0 = se[0], f.se_a1 = se[1], f.se_a2 = se[2], f.se_b1 = se[3], f.se_b2 = se[4];
    f.se_c0 = se[5], f.se_c1 = se[6], f.se_c2 = se[7], f.se_d1 = se[8], f.se_d2 = se[9];
    S const nan = std::numeric_limits<S>::quiet_NaN();
    f.mean_folded_deg = f.branch_vectors == 0 ? nan : fold_sum / S(f.branch_vectors);
    f.sliding_mean_folded_deg = f.sliding_branch_vectors == 0 ? nan : fold_sum_sliding / S(f.sliding_branch_vectors);
    // Residual: the half-turn histogram H_k = count_k / (2 Np Δ) against the exact bin average of Ω.
    f.residual_bins = bins;
    S const to_density = 1 / (2 * S(f.counted_bodies) * width);
    S r2 = 0, n2 = 0;
    for (std::size_t k = 0; k < bins; ++k) {
      S const lo = S(k) * width, hi = S(k + 1) * width;
      S const model = N0 / (2 * pi) * (f.a0 + f.a1 * bin_average_cos(2, lo, hi) + f.a2 * bin_average_cos(4, lo, hi));
      S const d = counts[k] * to_density - model;
      r2 += d * d;
      n2 += cluster2[k] * to_density * to_density;
    }
    f.fit_rms = std::sqrt(r2 / S(bins));
    f.noise_rms = std::sqrt(n2 / S(bins));
    return f;
  }

  /// Rose histogram of Ω(ϕ) (or of Ω^s(ϕ) with sliding_only) in `bins` ≥ 1 equal bins; bin k covers
  /// [k·Δ, (k+1)·Δ) degrees, Δ = 360°/bins (full_turn) or 180°/bins (half_turn). Values are per radian, like Ω:
  /// count/(Np·Δ) for full_turn, count/(2·Np·Δ) for half_turn (each bin then holds ϕ and ϕ + 180°), so both
  /// estimate Ω at the bin and Σ_k value_k·Δ = N (full) or N/2 (half). Same counting and errors as from_records.
  template <class Flags>
  static std::vector<S> histogram(std::vector<engine::contact_record<S>> const& records, Flags const& on_contour,
                                  std::size_t bins, rose_range range, bool sliding_only = false) {
    if (bins == 0) throw invalid_argument("fabric::histogram: needs at least 1 bin, got 0");
    std::size_t const np = count_bodies(on_contour);
    if (np == 0)
      throw invalid_argument(polygrain::detail::concat("fabric::histogram: no body is counted (all ", on_contour.size(),
                                                       " are flagged on the contour)"));
    std::vector<S> h(bins, S(0));
    bool const full = range == rose_range::full_turn;
    for (auto const& rec : records) {
      if (sliding_only && !rec.force.sliding) {
        for_counted_ends(rec, on_contour, [](vec2<S> const&) {});  // still validate the record
        continue;
      }
      for_counted_ends(rec, on_contour,
                       [&](vec2<S> const& b) { h[full ? full_turn_bin(b, bins) : half_turn_bin(b, bins)] += 1; });
    }
    S const width = (full ? 2 * pi : pi) / S(bins);
    S const to_density = 1 / ((full ? 1 : 2) * S(np) * width);
    for (auto& v : h) v *= to_density;
    return h;
  }

 private:
  S series(S phi_deg, S x0, S x1, S x2) const {
    S const t = phi_deg * pi / 180;
    return N0 / (2 * pi) * (x0 + x1 * std::cos(2 * t) + x2 * std::cos(4 * t));
  }

  /// (1/(hi − lo)) ∫_lo^hi cos(mϕ) dϕ, radians.
  static S bin_average_cos(int m, S lo, S hi) {
    return (std::sin(S(m) * hi) - std::sin(S(m) * lo)) / (S(m) * (hi - lo));
  }

  template <class Flags>
  static std::size_t count_bodies(Flags const& on_contour) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < std::size_t(on_contour.size()); ++k)
      if (!static_cast<bool>(on_contour[k])) ++n;
    return n;
  }

  /// Calls fn(branch vector) for each end of the contact whose body is counted, after checking the record.
  template <class Flags, class Fn>
  static void for_counted_ends(engine::contact_record<S> const& rec, Flags const& on_contour, Fn&& fn) {
    std::uint32_t const ends[2] = {contact::first_of(rec.key), contact::second_of(rec.key)};
    vec2<S> const* const branch[2] = {&rec.geometry.branch_i, &rec.geometry.branch_j};
    for (int e = 0; e < 2; ++e) {
      std::uint32_t const k = ends[e];
      if (std::size_t(k) >= std::size_t(on_contour.size()))
        throw invalid_argument(polygrain::detail::concat("fabric: contact (", ends[0], ", ", ends[1], ") names body ",
                                                         k, " but only ", on_contour.size(),
                                                         " bodies have a contour flag"));
      if (static_cast<bool>(on_contour[k])) continue;
      vec2<S> const& b = *branch[e];
      if (!std::isfinite(b.x()) || !std::isfinite(b.y()) || (b.x() == 0 && b.y() == 0))
        throw invalid_argument(polygrain::detail::concat("fabric: contact (", ends[0], ", ", ends[1],
                                                         ") has branch vector (", b.x(), ", ", b.y(), ") at body ", k,
                                                         ": its orientation is undefined"));
      fn(b);
    }
  }

  static std::size_t bin_index(S deg, S span, std::size_t bins) {
    S const x = std::floor(deg / span * S(bins));
    if (!(x > 0)) return 0;
    return x >= S(bins) ? bins - 1 : std::size_t(x);
  }
  static S angle_deg(vec2<S> const& b) {
    S const t = std::atan2(b.y(), b.x()) * 180 / pi;  // (−180°, 180°]
    return t < 0 ? t + 360 : t;                       // [0°, 360°] (360 only by rounding of −0·)
  }
  static std::size_t full_turn_bin(vec2<S> const& b, std::size_t bins) {
    S t = angle_deg(b);
    if (t >= 360) t -= 360;
    return bin_index(t, 360, bins);
  }
  static std::size_t half_turn_bin(vec2<S> const& b, std::size_t bins) {
    S t = angle_deg(b);
    if (t >= 180) t -= 180;
    if (t >= 180) t -= 180;
    return bin_index(t, 180, bins);
  }
};

}  // namespace polygrain::analysis
