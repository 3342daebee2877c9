// SPDX-License-Identifier: MIT
// A contact law written by a user, outside the library: Hertz-like on the penetration depth δ = A/L_c, with a
// Tsuji dashpot, a Mindlin-like incremental tangential spring kept in its own history and a Coulomb cap. It is
// checked by the conformance kit, then drives a 6×6 Voronoi sample settling under gravity on a fixed row.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "common/example_cli.hpp"
#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/testing/contact_law_conformance.hpp"

namespace contact = polygrain::contact;

// ---------------------------------------------------------------------------------------------------------
// The law. Nothing here is special to the library except the four names the contract asks for: scalar_type,
// history_type, the const call operator, and (optional) with_scalar<T>() for the kit's float/double check.
namespace user {

///   δ = A / max(L_c, L_min),  k_n(δ) = 3/2·k·√δ  (the tangent normal stiffness dfn/dδ)
///   fn = max(k·δ^{3/2} + β·√(m·k_n(δ))·v_n, 0)               (Hertz spring, Tsuji dashpot, no attraction)
///   ft_e ← ft_e + κ·k_n(δ)·v_t·dt,  |ft_e| ≤ μ·k·δ^{3/2}      (Mindlin-like incremental spring, return mapping)
///   ft = ft_e + β·√(m·κ·k_n(δ))·v_t
/// The Tsuji dashpot makes the restitution depend on β only (not on the impact speed).
template <class S = double>
class hertz_mindlin_law {
 public:
  using scalar_type = S;
  /// The tangential spring is incremental: its stiffness changes with δ, so the force, not a displacement, is
  /// what must be remembered. A scalar along t̂: it flips with the pair frame, so no swap_history() is needed.
  struct history_type {
    S ft_elastic{};  ///< elastic tangential force; 0 for a fresh contact
  };

  hertz_mindlin_law(S k, S kappa, S mu, S beta, S min_length)
      : m_k(k), m_kappa(kappa), m_mu(mu), m_beta(beta), m_min_length(min_length) {
    if (!(k > 0) || !(kappa >= 0) || !(mu >= 0) || !(beta >= 0) || !(min_length > 0))
      throw polygrain::invalid_argument("hertz_mindlin_law: expected k > 0, kappa >= 0, mu >= 0, beta >= 0, "
                                        "min_length > 0");
  }

  contact::contact_force<S> operator()(contact::contact_geometry<S> const& g, contact::contact_kinematics<S> const& k,
                                       history_type& h, S dt) const {
    S const depth = g.area / std::max(g.length, m_min_length);
    S const root = std::sqrt(depth);
    S const kn = S(1.5) * m_k * root;
    S const kt = m_kappa * kn;
    contact::contact_force<S> f;
    f.fn_elastic = m_k * depth * root;
    f.fn = std::max(f.fn_elastic + m_beta * std::sqrt(k.m_eff * kn) * k.vn, S(0));
    h.ft_elastic += kt * k.vt * dt;
    S const cap = m_mu * f.fn_elastic;
    if (std::abs(h.ft_elastic) > cap) {
      h.ft_elastic = std::copysign(cap, h.ft_elastic);  // return mapping: slides, and re-sticks on reversal
      f.sliding = true;
    }
    f.ft_elastic = h.ft_elastic;
    f.ft = h.ft_elastic + m_beta * std::sqrt(k.m_eff * kt) * k.vt;
    return f;
  }

  template <class T>
  hertz_mindlin_law<T> with_scalar() const {
    return hertz_mindlin_law<T>(T(m_k), T(m_kappa), T(m_mu), T(m_beta), T(m_min_length));
  }

  S k() const noexcept { return m_k; }

 private:
  S m_k, m_kappa, m_mu, m_beta, m_min_length;
};

/// Restitution of the law's normal part, from its own equation m·δ'' = −max(k·δ^{3/2} + β·√(1.5·m·k)·δ^{1/4}·δ', 0)
/// in units m = k = v0 = 1 (the answer depends on β only), by RK4 with the crossing δ = 0 interpolated. This is
/// the reference the kit's own collision is compared with: it knows nothing of the law's code.
inline double reference_restitution(double beta, double h) {
  auto accel = [beta](double x, double v) {
    double const d = std::max(x, 0.0);
    return -std::max(d * std::sqrt(d) + beta * std::sqrt(1.5 * std::sqrt(d)) * v, 0.0);
  };
  double x = 0, v = 1;
  for (long s = 0; s < 100000000; ++s) {
    double const k1x = v, k1v = accel(x, v);
    double const k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    double const k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    double const k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    double const xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    double const vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (s > 0 && xn <= 0) {
      double const u = x / (x - xn);  // linear interpolation of the crossing within the step
      return -(v + u * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return 0;
}

}  // namespace user

static_assert(contact::check_contact_law<user::hertz_mindlin_law<double>>());

// ---------------------------------------------------------------------------------------------------------

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/custom_contact_law");
  using law_type = user::hertz_mindlin_law<double>;
  // Units: ℓ = 1, ρ = 1 (mean polygon mass 1). k is chosen so that the tangent stiffness at the working depth
  // δ* = 1e-3 ℓ is 1 (t = 1 is then the contact time scale), g so that a contact carrying 2.5 polygons'
  // weight sits at δ*.
  double const ell = 1, rho = 1, depth_star = 1e-3 * ell;
  double const k = 1 / (1.5 * std::sqrt(depth_star));
  double const kappa = 2.0 / 3.0, mu = 0.5, beta = 0.6;
  double const g = k * depth_star * std::sqrt(depth_star) / (2.5 * rho * ell * ell);
  law_type const law(k, kappa, mu, beta, 1e-9 * ell);

  // 1. The conformance kit. kn is the secant stiffness at the kit's reference depth 0.01 ℓ (it only sets the
  //    force and time scales); the restitution is the law's own, from its equation.
  double const e_ref = user::reference_restitution(beta, 1e-5);
  double const e_ref_half = user::reference_restitution(beta, 5e-6);
  polygrain::testing::contact_law_options kit;
  kit.name = "user::hertz_mindlin_law";
  kit.kn = k * std::sqrt(0.01 * ell);  // secant stiffness at the kit's reference depth 0.01 ℓ
  kit.mu = mu;
  kit.length = ell;
  kit.restitution = e_ref;             // the law's own restitution, see below
  auto const report = polygrain::testing::check_contact_law(law, kit);
  std::printf("%s", report.summary().c_str());
  std::printf("reference restitution (RK4, h and h/2): %.9f %.9f\n", e_ref, e_ref_half);

  // 2. A simulation with it: a Voronoi sample settling under gravity in a container made of its own cells: the
  //    bottom lattice row and the left and right lattice columns are fixed (without side walls the pile,
  //    which starts with vertical sides, would slowly collapse sideways and never come to rest).
  int const n = opt.paper_scale() ? 12 : 6;
  auto const t = polygrain::geometry::voronoi_tessellation<double>(n, n, ell, opt.seed);
  auto const smp = polygrain::geometry::build_sample(t);
  auto scene = polygrain::engine::make_scene(smp.polygons, rho);
  std::vector<bool> fixed(scene.bodies.size(), false);
  std::size_t fixed_count = 0;
  for (std::size_t c = 0; c < scene.bodies.size(); ++c) {  // cell (c % n, c / n)
    if (c / std::size_t(n) != 0 && c % std::size_t(n) != 0 && c % std::size_t(n) != std::size_t(n) - 1) continue;
    fixed[c] = true;
    ++fixed_count;
    scene.bodies.mass[c] = scene.bodies.inertia[c] = scene.bodies.inv_mass[c] = scene.bodies.inv_inertia[c] = 0;
  }
  polygrain::simulation<law_type, polygrain::integrate::gear5<double>> sim(std::move(scene), law);
  sim.set_gravity({0, -g});
  double const dt = 0.004;  // stable for this law (the pile settles); the paper's law needs ≤ 0.002 (docs/engine.md)
  double const t_end = opt.paper_scale() ? 600 : 200;
  std::size_t const steps = std::size_t(t_end / dt);
  double weight = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) weight += fixed[i] ? 0 : sim.bodies().mass[i] * g;

  polygrain::io::csv_writer csv((opt.out / "custom_contact_law_settling.csv").string(),
                                {"time", "kinetic_energy", "contacts", "max_depth_ell", "sliding", "support_over_weight"});
  struct stats {
    double kinetic = 0, max_depth = 0, support = 0;
    std::size_t sliding = 0;
  };
  auto measure = [&] {
    stats s;
    auto const& b = sim.bodies();
    for (std::size_t i = 0; i < sim.size(); ++i)
      if (!fixed[i]) s.kinetic += 0.5 * (b.mass[i] * b.v[i].squaredNorm() + b.inertia[i] * b.omega[i] * b.omega[i]);
    for (auto const& c : sim.contacts()) {
      s.max_depth = std::max(s.max_depth, c.geometry.area / c.geometry.length);
      s.sliding += c.force.sliding ? 1 : 0;
      // Force on i is −fn·n̂ − ft·t̂, on j the opposite: what the fixed cells push up with.
      auto const f_i = -c.force.fn * c.geometry.normal - c.force.ft * c.geometry.tangent;
      std::uint32_t const i = contact::first_of(c.key), j = contact::second_of(c.key);
      if (fixed[i] && !fixed[j]) s.support -= f_i.y();
      if (fixed[j] && !fixed[i]) s.support += f_i.y();
    }
    return s;
  };
  std::size_t const every = std::max<std::size_t>(1, steps / 200);
  double peak_kinetic = 0;
  for (std::size_t s = 1; s <= steps; ++s) {
    sim.step(dt);
    if (s % every == 0) {
      auto const m = measure();
      peak_kinetic = std::max(peak_kinetic, m.kinetic);
      csv.row(sim.time(), m.kinetic, sim.contacts().size(), m.max_depth / ell, m.sliding, m.support / weight);
    }
  }
  auto const end = measure();
  std::size_t const free_bodies = sim.size() - fixed_count;
  double const contacts_per_free = 2.0 * double(sim.contacts().size()) / double(free_bodies);
  // Settled: kinetic energy down by 1e6 from its peak and the fixed cells carrying the weight (force balance).
  bool const settled = end.kinetic < 1e-6 * peak_kinetic;
  bool const balanced = std::abs(end.support / weight - 1) < 1e-3;
  std::printf("simulation: %zu polygons (%zu fixed), %zu steps of %.3g, t = %.1f\n", sim.size(), fixed_count, steps,
              dt, sim.time());
  std::printf("  contacts %zu (%.2f per free polygon), %zu sliding, max depth %.3g ell (target %.3g)\n",
              sim.contacts().size(), contacts_per_free, end.sliding, end.max_depth / ell, depth_star / ell);
  std::printf("  kinetic energy %.3g (peak %.3g), support / weight = %.6f\n", end.kinetic, peak_kinetic,
              end.support / weight);

  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object()
      .member("example", "custom_contact_law: a user-written Hertz-Mindlin-like law, kit + simulation")
      .member("fidelity", opt.fidelity)
      .member("kit_checks", static_cast<unsigned long long>(report.size()))
      .member("kit_failures", static_cast<unsigned long long>(report.failures()))
      .member("kit", report.passed() ? "MATCH" : "MISS")
      .member("reference_restitution", e_ref)
      .member("polygons", static_cast<unsigned long long>(sim.size()))
      .member("steps", static_cast<unsigned long long>(steps))
      .member("contacts_per_free_polygon", contacts_per_free)
      .member("max_depth_ell", end.max_depth / ell)
      .member("kinetic_energy_end_over_peak", end.kinetic / peak_kinetic)
      .member("support_over_weight", end.support / weight)
      .member("settled", settled ? "MATCH" : "MISS")
      .member("force_balance", balanced ? "MATCH" : "MISS")
      .end_object();
  js << '\n';
  return report.passed() && settled && balanced ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "custom_contact_law: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("custom_contact_law", argc, argv, run_example); }
