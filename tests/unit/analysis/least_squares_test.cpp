// SPDX-License-Identifier: MIT
// least_squares: exact data recovered to round-off, a hand-computed regression, the coverage of the standard
// errors on noisy synthetic data (2000 repetitions; expected rates from Student's t), the exponential fits, the
// Taylor and stress–dilatancy wrappers, and the input checks.
#include "polygrain/analysis/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/taylor_fits.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"

namespace pa = polygrain::analysis;
using fit = pa::least_squares_fit<double>;

namespace {
constexpr double pi = 3.14159265358979323846;

/// Standard normal deviate by Box–Muller from polygrain::uniform01 (1 − u in (0, 1] keeps the log finite).
double gauss(std::mt19937_64& rng) {
  double const u1 = 1 - polygrain::uniform01(rng), u2 = polygrain::uniform01(rng);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * pi * u2);
}

std::vector<double> grid(std::size_t n, double lo, double hi) {
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = lo + (hi - lo) * double(k) / double(n - 1);
  return x;
}

/// Counts |estimate − truth| < 1·SE and < 2·SE.
struct coverage {
  std::size_t in1 = 0, in2 = 0, total = 0;
  void add(double estimate, double truth, double se) {
    double const z = std::abs(estimate - truth) / se;
    in1 += z < 1;
    in2 += z < 2;
    ++total;
  }
  double one() const { return double(in1) / double(total); }
  double two() const { return double(in2) / double(total); }
};

// P(|t_ν| < 1), P(|t_ν| < 2) for the degrees of freedom used below (numerical integration of the t density).
constexpr double t48_1 = 0.6777, t48_2 = 0.9488;  // ν = 48
constexpr double t47_1 = 0.6776, t47_2 = 0.9487;  // ν = 47
constexpr double t38_1 = 0.6764, t38_2 = 0.9473;  // ν = 38
constexpr double t6_1 = 0.6441, t6_2 = 0.9076;    // ν = 6
constexpr double z_1 = 0.6827, z_2 = 0.9545;      // normal

void check_rate(char const* what, coverage const& c, double expect1, double expect2) {
  CAPTURE(what, c.total, c.one(), c.two(), expect1, expect2);
  CHECK(std::abs(c.one() - expect1) < 0.03);
  CHECK(std::abs(c.two() - expect2) < 0.02);
}
}  // namespace

TEST_CASE("least squares: exact polynomial and general designs are recovered to round-off",
          "[analysis][least_squares]") {
  auto const x = grid(12, -2, 3);
  std::vector<double> y;
  for (double v : x) y.push_back(1.5 - 2 * v + 0.25 * v * v + 0.125 * v * v * v);
  auto const f = pa::fit_polynomial(x, y, 3);
  double const truth[4] = {1.5, -2, 0.25, 0.125};
  for (int k = 0; k < 4; ++k) CHECK(std::abs(f.beta(k) - truth[k]) < 1e-12);
  CHECK(f.rss < 1e-24);
  CHECK(f.r_squared == Approx(1).epsilon(1e-12));
  CHECK(f.n == 12);
  CHECK(f.p == 4);
  CHECK(f.degrees_of_freedom() == 8);
  // Weighted: any positive weights reproduce exact data; a zero weight drops a point (here a corrupted one).
  std::mt19937_64 rng(3);
  std::vector<double> w, y_bad = y;
  for (std::size_t k = 0; k < x.size(); ++k) w.push_back(0.1 + polygrain::uniform01(rng));
  w[5] = 0;
  y_bad[5] += 100;
  auto const fw = pa::fit_polynomial(x, y_bad, 3, w);
  for (int k = 0; k < 4; ++k) CHECK(std::abs(fw.beta(k) - truth[k]) < 1e-12);
  CHECK(fw.n == 11);
  // Linear in x of order 1e5 and quadratic on [0, 0.7] (the units of Fig. 14 and of the q/p grid).
  std::vector<double> xb, yb;
  for (int k = 0; k < 10; ++k) {
    xb.push_back(2e4 + 1e4 * k);
    yb.push_back(8e4 - 0.5 * xb.back());
  }
  auto const fb = pa::fit_linear(xb, yb);
  CHECK(fb.beta(0) == Approx(8e4).epsilon(1e-12));
  CHECK(fb.beta(1) == Approx(-0.5).epsilon(1e-12));
  auto const xq = grid(8, 0, 0.7);
  std::vector<double> yq;
  for (double v : xq) yq.push_back(0.07 + 0.02 * v + 0.3 * v * v);
  auto const fq = pa::fit_quadratic(xq, yq);
  CHECK(std::abs(fq.beta(0) - 0.07) < 1e-12);
  CHECK(std::abs(fq.beta(1) - 0.02) < 1e-12);
  CHECK(std::abs(fq.beta(2) - 0.3) < 1e-12);
  // A general design: y = 2 − sin x + 0.5 eˣ.
  fit::matrix X(12, 3);
  fit::vector yy(12);
  for (int r = 0; r < 12; ++r) {
    X(r, 0) = 1;
    X(r, 1) = std::sin(x[std::size_t(r)]);
    X(r, 2) = std::exp(x[std::size_t(r)]);
    yy(r) = 2 - X(r, 1) + 0.5 * X(r, 2);
  }
  auto const g = fit::solve(X, yy);
  CHECK(std::abs(g.beta(0) - 2) < 1e-12);
  CHECK(std::abs(g.beta(1) + 1) < 1e-12);
  CHECK(std::abs(g.beta(2) - 0.5) < 1e-12);
}

TEST_CASE("least squares: a simple regression by hand", "[analysis][least_squares]") {
  // x = 0..3, y = 1, 3, 2, 5: x̄ = 1.5, Sxx = 5, Sxy = 5.5 → b1 = 1.1, b0 = 1.1; residuals −0.1, 0.8, −1.3, 0.6,
  // RSS = 2.7, σ² = 1.35, se(b1) = √(σ²/Sxx), se(b0) = √(σ²(1/n + x̄²/Sxx)), cov = −x̄σ²/Sxx; TSS = 8.75.
  auto const f = pa::fit_linear(std::vector<double>{0, 1, 2, 3}, std::vector<double>{1, 3, 2, 5});
  CHECK(f.beta(0) == Approx(1.1).epsilon(1e-14));
  CHECK(f.beta(1) == Approx(1.1).epsilon(1e-14));
  CHECK(f.rss == Approx(2.7).epsilon(1e-14));
  CHECK(f.residual_variance == Approx(1.35).epsilon(1e-14));
  CHECK(f.standard_error(1) == Approx(std::sqrt(0.27)).epsilon(1e-14));
  CHECK(f.standard_error(0) == Approx(std::sqrt(0.945)).epsilon(1e-14));
  CHECK(f.covariance(0, 1) == Approx(-0.405).epsilon(1e-14));
  CHECK(f.covariance(1, 0) == Approx(-0.405).epsilon(1e-14));
  CHECK(f.unscaled_covariance(1, 1) == Approx(0.2).epsilon(1e-14));
  CHECK(f.r_squared == Approx(1 - 2.7 / 8.75).epsilon(1e-14));
  fit::vector const row = fit::vector::LinSpaced(2, 1, 4);  // (1, 4)
  CHECK(f.predict(row) == Approx(5.5));
  // Scaling all weights changes nothing.
  auto const fw =
      pa::fit_linear(std::vector<double>{0, 1, 2, 3}, std::vector<double>{1, 3, 2, 5}, std::vector<double>{7, 7, 7, 7});
  CHECK(fw.beta(1) == Approx(1.1).epsilon(1e-14));
  CHECK(fw.standard_error(1) == Approx(std::sqrt(0.27)).epsilon(1e-13));
  CHECK(fw.r_squared == Approx(f.r_squared).epsilon(1e-13));
}

TEST_CASE("least squares: error bars cover the truth at the stated rate", "[analysis][least_squares]") {
  std::mt19937_64 rng(8675309);
  std::size_t const reps = 2000;
  auto const x = grid(50, 0, 1);
  coverage lin0, lin1, q0, q1, q2, w1, w1_known;
  std::vector<double> y(x.size()), yw(x.size()), w(x.size());
  for (std::size_t rep = 0; rep < reps; ++rep) {
    // Linear and quadratic, homoscedastic σ = 0.1.
    for (std::size_t k = 0; k < x.size(); ++k) y[k] = 1 + 2 * x[k] + 0.1 * gauss(rng);
    auto const l = pa::fit_linear(x, y);
    lin0.add(l.beta(0), 1, l.standard_error(0));
    lin1.add(l.beta(1), 2, l.standard_error(1));
    for (std::size_t k = 0; k < x.size(); ++k) y[k] = 0.5 - x[k] + 3 * x[k] * x[k] + 0.1 * gauss(rng);
    auto const q = pa::fit_quadratic(x, y);
    q0.add(q.beta(0), 0.5, q.standard_error(0));
    q1.add(q.beta(1), -1, q.standard_error(1));
    q2.add(q.beta(2), 3, q.standard_error(2));
    // Heteroscedastic σ_i = 0.05(1 + 3x_i) with w_i = 1/σ_i²: estimated σ² (t_48) and known σ (normal).
    for (std::size_t k = 0; k < x.size(); ++k) {
      double const s = 0.05 * (1 + 3 * x[k]);
      w[k] = 1 / (s * s);
      yw[k] = -1 + 0.5 * x[k] + s * gauss(rng);
    }
    auto const fw = pa::fit_linear(x, yw, w);
    w1.add(fw.beta(1), 0.5, fw.standard_error(1));
    w1_known.add(fw.beta(1), 0.5, std::sqrt(fw.unscaled_covariance(1, 1)));
  }
  check_rate("lin0", lin0, t48_1, t48_2);
  check_rate("lin1", lin1, t48_1, t48_2);
  check_rate("q0", q0, t47_1, t47_2);
  check_rate("q1", q1, t47_1, t47_2);
  check_rate("q2", q2, t47_1, t47_2);
  check_rate("w1", w1, t48_1, t48_2);
  check_rate("w1_known", w1_known, z_1, z_2);
}

TEST_CASE("least squares: exponential fits recover h0 and x0, with covering error bars", "[analysis][least_squares]") {
  // Fig. 14 scale: h0 = 8e4 MPa, n0 = 0.066, n_s in [0.01, 0.2].
  double const h0 = 8e4, x0 = 0.066;
  auto const x = grid(40, 0.01, 0.2);
  std::vector<double> h;
  for (double v : x) h.push_back(h0 * std::exp(-v / x0));
  auto const el = pa::fit_exponential_log(x, h);
  CHECK(el.h0 == Approx(h0).epsilon(1e-12));
  CHECK(el.x0 == Approx(x0).epsilon(1e-12));
  CHECK(el.iterations == 0);
  CHECK(el(0.1) == Approx(h0 * std::exp(-0.1 / x0)));
  auto const en = pa::fit_exponential_nonlinear(x, h);
  CHECK(en.h0 == Approx(h0).epsilon(1e-9));
  CHECK(en.x0 == Approx(x0).epsilon(1e-9));
  // From a poor start (h0 off by 8×, x0 by 3×) to the same minimum.
  auto const far = pa::fit_exponential_nonlinear(x, h, 1e4, 0.2);
  CHECK(far.h0 == Approx(h0).epsilon(1e-9));
  CHECK(far.x0 == Approx(x0).epsilon(1e-9));

  std::mt19937_64 rng(2718);
  coverage log_h0, log_x0, nl_h0, nl_x0;
  std::vector<double> hm(x.size()), ha(x.size());
  std::size_t iterations = 0;
  for (std::size_t rep = 0; rep < 2000; ++rep) {
    for (std::size_t k = 0; k < x.size(); ++k) {
      hm[k] = h[k] * std::exp(0.05 * gauss(rng));  // multiplicative noise: the log fit's model
      ha[k] = h[k] + 0.01 * h0 * gauss(rng);       // additive noise: the nonlinear fit's model
    }
    auto const a = pa::fit_exponential_log(x, hm);
    log_h0.add(a.h0, h0, a.se_h0);
    log_x0.add(a.x0, x0, a.se_x0);
    auto const b = pa::fit_exponential_nonlinear(x, ha, h0 / 2, x0 * 2);
    nl_h0.add(b.h0, h0, b.se_h0);
    nl_x0.add(b.x0, x0, b.se_x0);
    iterations = std::max(iterations, b.iterations);
  }
  // The delta method is first order, so the rates are only asymptotically those of t_38.
  check_rate("log_h0", log_h0, t38_1, t38_2);
  check_rate("log_x0", log_x0, t38_1, t38_2);
  check_rate("nl_h0", nl_h0, t38_1, t38_2);
  check_rate("nl_x0", nl_x0, t38_1, t38_2);
  CAPTURE(iterations);
  CHECK(iterations < 50);
}

TEST_CASE("least squares: the Taylor and stress-dilatancy wrappers name the coefficients",
          "[analysis][least_squares]") {
  auto const a = grid(8, 0, 0.05);
  std::vector<double> E, nu, alpha;
  for (double v : a) {
    E.push_back(300 - 2000 * v);
    nu.push_back(0.1 + 0.5 * v + 20 * v * v);
    alpha.push_back(0.01 + 4 * v);
  }
  auto const t = pa::elastic_taylor_fits<>::from(a, E, nu, alpha);
  CHECK(t.E0 == Approx(300).epsilon(1e-12));
  CHECK(t.E1 == Approx(-2000).epsilon(1e-11));
  CHECK(t.nu0 == Approx(0.1).epsilon(1e-11));
  CHECK(t.nu1 == Approx(0.5).epsilon(1e-9));
  CHECK(t.nu2 == Approx(20).epsilon(1e-9));
  CHECK(t.alpha0 == Approx(0.01).epsilon(1e-11));
  CHECK(t.alpha1 == Approx(4).epsilon(1e-11));
  CHECK(t.r_squared_nu == Approx(1));
  CHECK(t.n == 8);

  // The paper's Fig. 11 lines, with 1° noise on 8 states: the errors follow t_6 (±1 SE covers only 64 %).
  auto const qp = grid(8, 0, 0.7);
  std::vector<double> phi(qp.size()), psi(qp.size());
  std::mt19937_64 rng(46);
  coverage c_psi0, c_psi1, c_transition;
  double const transition = (90 - 46.0) / 88.3;
  for (std::size_t rep = 0; rep < 2000; ++rep) {
    for (std::size_t k = 0; k < qp.size(); ++k) {
      phi[k] = 78.9 + 59.1 * qp[k] + gauss(rng);
      psi[k] = 46.0 + 88.3 * qp[k] + gauss(rng);
    }
    auto const s = pa::stress_dilatancy_fits<>::from(qp, phi, psi);
    c_psi0.add(s.psi0, 46, s.se_psi0);
    c_psi1.add(s.psi1, 88.3, s.se_psi1);
    c_transition.add(s.q_over_p_at_psi(90), transition, s.q_over_p_at_psi_se(90));
  }
  check_rate("c_psi0", c_psi0, t6_1, t6_2);
  check_rate("c_psi1", c_psi1, t6_1, t6_2);
  check_rate("c_transition", c_transition, t6_1, t6_2);
  for (std::size_t k = 0; k < qp.size(); ++k) {
    phi[k] = 78.9 + 59.1 * qp[k];
    psi[k] = 46.0 + 88.3 * qp[k];
  }
  auto const s = pa::stress_dilatancy_fits<>::from(qp, phi, psi);
  CHECK(s.phi0 == Approx(78.9).epsilon(1e-13));
  CHECK(s.phi1 == Approx(59.1).epsilon(1e-13));
  CHECK(s.psi0 == Approx(46).epsilon(1e-13));
  CHECK(s.psi1 == Approx(88.3).epsilon(1e-13));
  CHECK(s.q_over_p_at_psi(90) == Approx(0.498).margin(5e-4));   // docs/model.md §2, Fig. 11
  CHECK(s.psi0 + s.psi1 * 0.65 == Approx(103.4).margin(0.05));  // ψ(0.65)
  REQUIRE_THROWS_AS(pa::stress_dilatancy_fits<>::from(qp, phi, std::vector<double>(3)), polygrain::invalid_argument);
  REQUIRE_THROWS_AS(pa::elastic_taylor_fits<>::from(a, E, nu, std::vector<double>(2)), polygrain::invalid_argument);
}

TEST_CASE("least squares: bad inputs are rejected with a clear error", "[analysis][least_squares]") {
  using Catch::Matchers::Contains;
  std::vector<double> const x = {0, 1, 2}, y = {1, 2, 4};
  REQUIRE_THROWS_WITH(pa::fit_quadratic(x, y), Contains("3 points of positive weight for 3 coefficients"));
  REQUIRE_THROWS_WITH(pa::fit_linear(std::vector<double>{0, 1}, std::vector<double>{1, 2}),
                      Contains("need more points than coefficients"));
  REQUIRE_THROWS_WITH(pa::fit_linear(x, std::vector<double>{1, 2}), Contains("x has 3 values but y has 2"));
  REQUIRE_THROWS_WITH(pa::fit_linear(std::vector<double>{0, std::nan(""), 2}, y), Contains("x[1]"));
  REQUIRE_THROWS_WITH(pa::fit_linear(x, std::vector<double>{1, std::numeric_limits<double>::infinity(), 2}),
                      Contains("y[1]"));
  REQUIRE_THROWS_WITH(pa::fit_linear(x, y, std::vector<double>{1, -1, 1}), Contains("w[1] = -1"));
  REQUIRE_THROWS_WITH(pa::fit_linear(x, y, std::vector<double>{1, 0, 1}), Contains("2 points of positive weight"));
  REQUIRE_THROWS_WITH(pa::fit_linear(x, y, std::vector<double>{1, 1}), Contains("3 points but 2 weights"));
  // Singular designs: x constant; two identical columns.
  REQUIRE_THROWS_AS(pa::fit_linear(std::vector<double>{2, 2, 2, 2}, std::vector<double>{1, 2, 3, 4}),
                    polygrain::numerical_error);
  REQUIRE_THROWS_WITH(pa::fit_linear(std::vector<double>{2, 2, 2, 2}, std::vector<double>{1, 2, 3, 4}),
                      Contains("singular design"));
  fit::matrix X(4, 2);
  X << 1, 2, 1, 2, 1, 2, 1, 2;
  REQUIRE_THROWS_WITH(fit::solve(X, fit::vector::Ones(4)), Contains("singular design"));
  fit::matrix Z = fit::matrix::Zero(4, 2);
  Z.col(0).setOnes();
  REQUIRE_THROWS_WITH(fit::solve(Z, fit::vector::Ones(4)), Contains("column 1 is zero"));
  REQUIRE_THROWS_WITH(fit::solve(fit::matrix(4, 0), fit::vector::Ones(4)), Contains("no columns"));
  // Exponential fits.
  REQUIRE_THROWS_WITH(pa::fit_exponential_log(x, std::vector<double>{1, 0, 2}), Contains("h[1] = 0"));
  REQUIRE_THROWS_WITH(pa::fit_exponential_log(x, std::vector<double>{1, -3, 2}), Contains("must be finite and > 0"));
  REQUIRE_THROWS_WITH(pa::fit_exponential_log(x, std::vector<double>{2, 2, 2}), Contains("slope of ln h"));
  REQUIRE_THROWS_WITH(pa::fit_exponential_nonlinear(std::vector<double>{0, 1}, std::vector<double>{2, 1}, 2.0, 1.0),
                      Contains("need at least 3"));
  REQUIRE_THROWS_WITH(pa::fit_exponential_nonlinear(x, y, 1.0, 0.0), Contains("bad start"));
  REQUIRE_THROWS_WITH(pa::fit_exponential_nonlinear(x, std::vector<double>{1, std::nan(""), 2}, 1.0, 1.0),
                      Contains("not finite"));
  REQUIRE_THROWS_AS(pa::fit_exponential_nonlinear(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3}, 1.0, 1.0),
                    polygrain::numerical_error);
}
