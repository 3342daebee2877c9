// SPDX-License-Identifier: MIT
// Integrator measurements for docs/integrators.md: cost per body-step of predict + correct on 10⁴ bodies, the
// stability limit ω·dt (bounded growth over a long run) on undamped and damped oscillators and γ·dt for pure
// drag, and the largest stable dt of a damped contact lattice with the paper's parameters. Plain std::chrono
// timing loop; prints tables.   integrators_bench [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "polygrain/core/body_store.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/integrator.hpp"
#include "polygrain/integrate/symplectic_euler.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

namespace {

using bodies_t = polygrain::body_store<double>;
using polygrain::integrate::force_dependence;

bool g_quick = false;

// ---------------------------------------------------------------------------------------------------------
// Cost: predict + correct only (the force stage is not timed; f and τ stay at random values).
template <class I>
double ns_per_body_step(std::size_t n_bodies) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  bodies_t b;
  for (std::size_t i = 0; i < n_bodies; ++i) {
    b.add({u(rng), u(rng)}, u(rng), 1 + 0.5 * u(rng), 0.2 + 0.1 * u(rng), 0);
    b.f[i] = {1e-3 * u(rng), 1e-3 * u(rng)};
    b.tau[i] = 1e-4 * u(rng);
  }
  I integ{};
  std::vector<typename I::per_body_type> aux(b.size());
  double const dt = 1e-3;
  integ.initialize(b, aux, dt);
  int const steps = g_quick ? 20 : 200, repeats = g_quick ? 2 : 7;
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    auto const t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) {
      integ.predict(b, aux, dt);
      integ.correct(b, aux, dt);
    }
    auto const t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / (double(steps) * n_bodies));
  }
  volatile double sink = b.x[n_bodies / 2].x();  // keep the loops
  (void)sink;
  return best;
}

// ---------------------------------------------------------------------------------------------------------
// Stability of one degree of freedom: q'' = −ω² q − 2ζω q' (ω = 1), or pure drag v' = −γ v (γ = 1).
template <class I>
bool oscillator_stable(double s, double zeta, bool drag, long steps) {
  bodies_t b;
  b.add({drag ? 0.0 : 1.0, 0.0}, 0, 1.0, 1.0, 0);
  if (drag) b.v[0] = {1, 0};
  double const w = drag ? 0 : 1, g = drag ? 1 : 2 * zeta;
  auto force = [&](bodies_t& st) {
    st.clear_forces();
    st.f[0].x() = -(w * w * st.x[0].x() + g * st.v[0].x());
  };
  I integ{};
  std::vector<typename I::per_body_type> aux(1);
  force(b);
  integ.initialize(b, aux, s);
  for (long k = 0; k < steps; ++k) {
    integ.predict(b, aux, s);
    force(b);
    integ.correct(b, aux, s);
    double const amp = drag ? std::abs(b.v[0].x()) : std::hypot(b.x[0].x(), b.v[0].x());
    if (!(amp <= 10)) return false;
  }
  return true;
}

// First instability: scan upwards in steps of 0.5 %, then bisect.
template <class Stable>
double first_instability(Stable const& stable, double start, double s_max) {
  double last = 0, s = start;
  while (s < s_max && stable(s)) {
    last = s;
    s *= 1.005;
  }
  if (s >= s_max) return s_max;
  double lo = last, hi = s;
  for (int it = 0; it < 20; ++it) {
    double const m = 0.5 * (lo + hi);
    (stable(m) ? lo : hi) = m;
  }
  return lo;
}

// ---------------------------------------------------------------------------------------------------------
// A linear model of the paper's contact network: a periodic triangular lattice (6 contacts per body, spacing ℓ,
// contact point at the bond midpoint, lever ℓ/2) of bodies of mass m = ρℓ² and inertia mℓ²/6 (a square of side
// ℓ), with the paper's law linearised about a flat contact: normal spring kn and dashpot γn·m_eff, tangential
// spring kt = 0.33 kn and dashpot γt·m_eff, m_eff = m/2. Units: ℓ = m = kn = 1, so t_s = 1.
struct lattice {
  int nx, ny;
  double gamma_n, gamma_t, kt;
  std::vector<std::pair<int, int>> bonds;
  std::vector<polygrain::vec2<double>> normal, rest;

  lattice(int nx_, int ny_, double gn, double gt, double kt_) : nx(nx_), ny(ny_), gamma_n(gn), gamma_t(gt), kt(kt_) {
    auto id = [&](int i, int j) { return ((j + ny) % ny) * nx + (i + nx) % nx; };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // neighbours at 0°, 60°, 120° of a triangular lattice stored as rows offset by half a spacing
        int const odd = j & 1;
        bonds.push_back({id(i, j), id(i + 1, j)});
        bonds.push_back({id(i, j), id(i + odd, j + 1)});
        bonds.push_back({id(i, j), id(i - 1 + odd, j + 1)});
        double const c = 0.5, s = std::sqrt(3.0) / 2;
        normal.push_back({1, 0});
        normal.push_back({c, s});
        normal.push_back({-c, s});
      }
  }
  bodies_t make(unsigned seed) const {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    bodies_t b;
    polygrain::vec2<double> mean = polygrain::vec2<double>::Zero();
    for (int k = 0; k < nx * ny; ++k) {
      b.add({0, 0}, 0, 1.0, 1.0 / 6, 0);  // x holds the displacement from the lattice site
      b.v[k] = {u(rng), u(rng)};
      b.omega[k] = u(rng);
      mean += b.v[k] / double(nx * ny);
    }
    for (auto& v : b.v) v -= mean;  // no rigid drift: the zero-frequency mode would read as growth
    return b;
  }
  void forces(bodies_t& b) const {
    b.clear_forces();
    double const r = 0.5, m_eff = 0.5;
    for (std::size_t c = 0; c < bonds.size(); ++c) {
      auto [i, j] = bonds[c];
      auto const& n = normal[c];
      polygrain::vec2<double> const t(-n.y(), n.x());
      // relative displacement and velocity of i with respect to j at the contact (i → j along n)
      auto const du = b.x[i] - b.x[j];
      auto const dv = b.v[i] - b.v[j];
      double const dn = du.dot(n), vn = dv.dot(n);
      double const dt_ = du.dot(t) + r * (b.theta[i] + b.theta[j]);
      double const vt = dv.dot(t) + r * (b.omega[i] + b.omega[j]);
      double const fn = -(1.0 * dn + gamma_n * m_eff * vn);
      double const ft = -(kt * dt_ + gamma_t * m_eff * vt);
      polygrain::vec2<double> const f = fn * n + ft * t;
      b.f[i] += f;
      b.f[j] -= f;
      b.tau[i] += r * ft;  // lever r n: (r n) × (ft t) = r ft
      b.tau[j] += r * ft;  // lever −r n on j, force −f: (−r n) × (−ft t) = r ft
    }
  }
};

template <class I>
bool lattice_stable(lattice const& lat, double dt, long steps) {
  bodies_t b = lat.make(7);
  I integ{};
  std::vector<typename I::per_body_type> aux(b.size());
  lat.forces(b);
  integ.initialize(b, aux, dt);
  for (long k = 0; k < steps; ++k) {
    integ.predict(b, aux, dt);
    lat.forces(b);
    integ.correct(b, aux, dt);
    if (k % 64 == 0) {
      double amp = 0;
      for (std::size_t i = 0; i < b.size(); ++i)
        amp = std::max({amp, b.v[i].norm(), std::abs(b.omega[i]), b.x[i].norm()});
      if (!(amp <= 100)) return false;
    }
  }
  return true;
}

template <class I>
void row(char const* name) {
  long const n_osc = g_quick ? 2000 : 10000;
  double const cost = ns_per_body_step<I>(10000);
  std::printf("%-26s %7.2f |", name, cost);
  for (double z : {0.0, 0.5, 3.54, 5.0})
    std::printf(" %7.4f",
                first_instability([&](double s) { return oscillator_stable<I>(s, z, false, n_osc); }, 0.001, 4.0));
  std::printf(" | %7.4f |",
              first_instability([&](double s) { return oscillator_stable<I>(s, 0, true, n_osc); }, 0.001, 4.0));
  long const n_lat = g_quick ? 1000 : 5000;
  lattice const paper(8, 8, 10, 2, 0.33), undamped(8, 8, 0, 0, 0.33);
  std::printf(" %7.4f %7.4f\n",
              first_instability([&](double dt) { return lattice_stable<I>(paper, dt, n_lat); }, 0.001, 4.0),
              first_instability([&](double dt) { return lattice_stable<I>(undamped, dt, n_lat); }, 0.01, 4.0));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  for (int a = 1; a < argc; ++a)
    if (std::strcmp(argv[a], "--quick") == 0) g_quick = true;
  using polygrain::integrate::gear;
  using polygrain::integrate::symplectic_euler;
  using polygrain::integrate::velocity_verlet;
  using P = force_dependence;
  std::printf("cost: ns per body-step (predict + correct, 10^4 bodies, min of repeats)\n");
  std::printf("stability (first instability, amplitude > 10x within %s steps): omega*dt at zeta = 0, 0.5, 3.54, 5;\n",
              g_quick ? "2000" : "10^4");
  std::printf("  gamma*dt for pure drag; dt/t_s of the paper's damped contact lattice (gamma_n = 10/t_s,\n");
  std::printf("  gamma_t = 2/t_s, kt = 0.33 kn) and of the same lattice undamped\n\n");
  std::printf("%-26s %7s | %7s %7s %7s %7s | %7s | %7s %7s\n", "integrator", "ns", "z=0", "z=0.5", "z=3.54", "z=5",
              "drag", "lattice", "undamp");
  row<symplectic_euler<>>("symplectic_euler");
  row<velocity_verlet<>>("velocity_verlet");
  row<velocity_verlet<double, P::positions_and_velocities>>("velocity_verlet<pv>");
  row<gear<3, double, P::positions>>("gear<3> positions");
  row<gear<3>>("gear<3> pos+vel");
  row<gear<4, double, P::positions>>("gear<4> positions");
  row<gear<4>>("gear<4> pos+vel");
  row<gear<5, double, P::positions>>("gear<5> positions");
  row<gear<5>>("gear<5> pos+vel (paper)");
  row<gear<6, double, P::positions>>("gear<6> positions");
  row<gear<6>>("gear<6> pos+vel");
  return 0;
}
