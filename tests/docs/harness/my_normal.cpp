// SPDX-License-Identifier: MIT
// Harness of the docs code blocks marked `<!-- doc-test: my_normal -->`: the block is the body of main(), where
// `my_normal<S>` is a user's normal part (a linear spring on the mean overlap depth, kn·A/L_c, standing in for
// the reader's own), and kt, mu, gamma_n, gamma_t hold the other parts' parameters. After the block, main checks
// that `my_law` is a contact law and that it pushes the bodies apart.
#include <polygrain/polygrain.hpp>

template <class S>
struct my_normal {
  using scalar_type = S;
  struct history_type {};
  S kn = 1;
  void contribute(polygrain::contact::contact_geometry<S> const& g, polygrain::contact::contact_kinematics<S> const&,
                  history_type&, S, polygrain::contact::contact_force<S>& f) const {
    S const fn = kn * g.area / g.length;
    f.fn += fn;
    f.fn_elastic += fn;
  }
};

int main() {
  double const kt = 0.33, mu = 0.25, gamma_n = 10, gamma_t = 2;
// [snippet]
  static_assert(polygrain::contact::is_contact_law_v<my_law>);
  polygrain::contact::contact_geometry<double> g;
  g.area = 1e-4;
  g.length = 1e-2;
  polygrain::contact::contact_kinematics<double> k;
  k.m_eff = 1;
  my_law::history_type h{};
  return law(g, k, h, 1e-3).fn > 0 ? 0 : 1;
}
