// SPDX-License-Identifier: MIT
// lab_simulation<S, Integrator> and make_lab_simulation(): the paper's virtual laboratory as one type: a Voronoi
// sample with the paper's contact law inside the stress-controlled external contour (docs/model.md §1.4–§1.7).
#pragma once

#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/protocol/protocol_parameters.hpp"

namespace polygrain::protocol {

/// The protocols' default integrator is velocity Verlet, not the paper's gear5: with the paper's damping gear5 is
/// stable only below ~0.003 t_s on Voronoi packings, Verlet to ~0.04 t_s, at a quarter of the cost per step
/// (docs/integrators.md). Pass integrate::gear5<S> (and dt ≤ 0.002) to run the paper's integrator.
template <class S = double, class Integrator = integrate::velocity_verlet<S>>
using lab_simulation = engine::simulation<contact::paper_law<S>, Integrator, boundary::stress_contour<S>>;

/// The sample's polygons as bodies of density material.rho, the paper's law from `p.material`, and the stress
/// contour with γb = p.gamma_b / t_s and p.damping, at zero load.
template <class S, class Integrator = integrate::velocity_verlet<S>>
lab_simulation<S, Integrator> make_lab_simulation(geometry::sample<S> const& sample, protocol_parameters<S> const& p,
                                                  Integrator integrator = {}) {
  p.validate();
  boundary::stress_contour_options<S> o;
  o.gamma_b = p.gamma_b / p.t_s();
  o.damping = p.damping;
  return lab_simulation<S, Integrator>(engine::make_scene(sample.polygons, p.material.rho),
                                       contact::make_paper_law(p.material), std::move(integrator),
                                       boundary::stress_contour<S>(o));
}

}  // namespace polygrain::protocol
