// SPDX-License-Identifier: MIT
// The Integrator contract: every library model satisfies it, near-misses do not, and the models reject bad
// arguments with messages that name the offending value.
#include "polygrain/integrate/integrator.hpp"

#include <vector>

#include "catch.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/symplectic_euler.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

namespace pi = polygrain::integrate;
using P = pi::force_dependence;
using bodies_t = polygrain::body_store<double>;

// --- models -------------------------------------------------------------------------------------------------
static_assert(pi::check_integrator<pi::symplectic_euler<>>());
static_assert(pi::check_integrator<pi::velocity_verlet<>>());
static_assert(pi::check_integrator<pi::velocity_verlet<float, P::positions_and_velocities>>());
static_assert(pi::check_integrator<pi::gear<3, double, P::positions>>());
static_assert(pi::check_integrator<pi::gear<4, float>>());
static_assert(pi::check_integrator<pi::gear5<long double>>());
static_assert(pi::check_integrator<pi::gear<6>>());
static_assert(pi::gear5<>::order == 5 && pi::velocity_verlet<>::order == 2 && pi::symplectic_euler<>::order == 1);
static_assert(std::is_empty_v<pi::velocity_verlet<>::per_body_type> &&
              std::is_empty_v<pi::symplectic_euler<>::per_body_type>);

// --- near-misses: each lacks exactly one requirement ----------------------------------------------------------
namespace near_miss {
template <class S>
struct base {
  using scalar_type = S;
  struct per_body_type {};
  static constexpr int order = 1;
  void initialize(polygrain::body_store<S>&, std::vector<per_body_type>&, S) {}
  void predict(polygrain::body_store<S>&, std::vector<per_body_type>&, S) {}
  void correct(polygrain::body_store<S>&, std::vector<per_body_type>&, S) {}
};
struct no_aux {
  using scalar_type = double;
  static constexpr int order = 1;
  void initialize(bodies_t&, std::vector<int>&, double) {}
  void predict(bodies_t&, std::vector<int>&, double) {}
  void correct(bodies_t&, std::vector<int>&, double) {}
};
struct runtime_order : base<double> {
  double order = 2;  // shadows the constant: not a constant expression of type int
};
struct zero_order : base<double> {
  static constexpr int order = 0;
};
struct integer_scalar {
  using scalar_type = int;
  struct per_body_type {};
  static constexpr int order = 1;
  void initialize(polygrain::body_store<int>&, std::vector<per_body_type>&, int) {}
  void predict(polygrain::body_store<int>&, std::vector<per_body_type>&, int) {}
  void correct(polygrain::body_store<int>&, std::vector<per_body_type>&, int) {}
};
struct no_initialize {
  using scalar_type = double;
  struct per_body_type {};
  static constexpr int order = 1;
  void predict(bodies_t&, std::vector<per_body_type>&, double) {}
  void correct(bodies_t&, std::vector<per_body_type>&, double) {}
};
struct one_phase {  // a classic do_step integrator: no predict/correct split
  using scalar_type = double;
  struct per_body_type {};
  static constexpr int order = 1;
  void initialize(bodies_t&, std::vector<per_body_type>&, double) {}
  void do_step(bodies_t&, std::vector<per_body_type>&, double) {}
};
struct wrong_aux_argument : base<double> {
  void correct(bodies_t&, std::vector<int>&, double) {}  // hides base::correct
};
struct aux_without_default {
  using scalar_type = double;
  struct per_body_type {
    explicit per_body_type(int) {}
  };
  static constexpr int order = 1;
  void initialize(bodies_t&, std::vector<per_body_type>&, double) {}
  void predict(bodies_t&, std::vector<per_body_type>&, double) {}
  void correct(bodies_t&, std::vector<per_body_type>&, double) {}
};
}  // namespace near_miss

static_assert(pi::is_integrator_v<near_miss::base<double>>, "the near-miss base itself is a model");
static_assert(!pi::is_integrator_v<near_miss::no_aux>);
static_assert(!pi::is_integrator_v<near_miss::runtime_order>);
static_assert(!pi::is_integrator_v<near_miss::zero_order>);
static_assert(!pi::is_integrator_v<near_miss::integer_scalar>);
static_assert(!pi::is_integrator_v<near_miss::no_initialize>);
static_assert(!pi::is_integrator_v<near_miss::one_phase>);
static_assert(!pi::is_integrator_v<near_miss::wrong_aux_argument>);
static_assert(!pi::is_integrator_v<near_miss::aux_without_default>);
static_assert(!pi::is_integrator_v<int>);

#if defined(__cpp_concepts)
static_assert(pi::Integrator<pi::gear5<>> && pi::Integrator<pi::velocity_verlet<float>>);
static_assert(!pi::Integrator<near_miss::one_phase>);
template <pi::Integrator I>
constexpr int order_of() {
  return I::order;
}
static_assert(order_of<pi::gear<4>>() == 4);
#endif

// --- argument checks ----------------------------------------------------------------------------------------
namespace {
bodies_t two_bodies() {
  bodies_t b;
  b.add({0, 0}, 0, 1, 1, 0);
  b.add({1, 0}, 0, 1, 1, 0);
  return b;
}
template <class I>
void check_rejects_bad_arguments(char const* name) {
  using Catch::Matchers::Contains;
  I integ;
  auto b = two_bodies();
  std::vector<typename I::per_body_type> aux(b.size()), short_aux(1);
  CAPTURE(name);
  REQUIRE_THROWS_AS(integ.initialize(b, aux, 0.0), polygrain::invalid_argument);
  REQUIRE_THROWS_WITH(integ.predict(b, aux, -0.5), Contains("dt = -0.5") && Contains("finite and > 0"));
  REQUIRE_THROWS_WITH(integ.correct(b, aux, std::nan("")), Contains("nan") && Contains("must be finite"));
  REQUIRE_THROWS_WITH(integ.predict(b, short_aux, 0.1), Contains("1 entries for 2 bodies"));
  REQUIRE_NOTHROW(integ.initialize(b, aux, 0.1));
  REQUIRE_NOTHROW(integ.predict(b, aux, 0.1));
  REQUIRE_NOTHROW(integ.correct(b, aux, 0.1));
}
}  // namespace

TEST_CASE("integrate: every model rejects a bad dt and a mis-sized auxiliary array", "[integrate][contract]") {
  check_rejects_bad_arguments<pi::symplectic_euler<>>("symplectic_euler");
  check_rejects_bad_arguments<pi::velocity_verlet<>>("velocity_verlet");
  check_rejects_bad_arguments<pi::velocity_verlet<double, P::positions_and_velocities>>("velocity_verlet<pv>");
  check_rejects_bad_arguments<pi::gear<3>>("gear<3>");
  check_rejects_bad_arguments<pi::gear5<>>("gear5");
}

TEST_CASE("integrate: gear refuses a correct whose dt differs from its predict", "[integrate][contract][gear]") {
  pi::gear5<> g;
  auto b = two_bodies();
  std::vector<pi::gear5<>::per_body_type> aux(b.size());
  g.initialize(b, aux, 0.1);
  g.predict(b, aux, 0.1);
  REQUIRE_THROWS_WITH(g.correct(b, aux, 0.2), Catch::Matchers::Contains("dt = 0.20000000000000001") &&
                                                  Catch::Matchers::Contains("preceding predict"));
}

TEST_CASE("integrate: an empty body store is a valid state", "[integrate][contract]") {
  bodies_t b;
  std::vector<pi::gear5<>::per_body_type> aux;
  pi::gear5<> g;
  REQUIRE_NOTHROW(g.initialize(b, aux, 0.1));
  REQUIRE_NOTHROW(g.predict(b, aux, 0.1));
  REQUIRE_NOTHROW(g.correct(b, aux, 0.1));
}
