// SPDX-License-Identifier: MIT
// polygrain: two-dimensional discrete-element simulation of convex polygons and the micro-mechanical
// analysis of their anisotropy (Alonso-Marroquín, Luding, Herrmann). Umbrella header: includes every public
// header except the Boost.Geometry reference (polygrain/geometry/boost_geometry*.hpp), which is heavy and
// used only as an oracle and for generation.
#pragma once

#include "polygrain/version.hpp"

#include "polygrain/core/body_store.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"
#include "polygrain/core/vec2.hpp"

#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "polygrain/geometry/mass_properties.hpp"
#include "polygrain/geometry/overlap.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/sample_options.hpp"
#include "polygrain/geometry/tessellation.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"

#include "polygrain/broadphase/brute_force.hpp"
#include "polygrain/broadphase/cell_list.hpp"

#include "polygrain/contact/composite_law.hpp"
#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/contact_table.hpp"
#include "polygrain/contact/cundall_strack.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/overlap_area_normal.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/contact/paper_law_parameters.hpp"
#include "polygrain/contact/viscous_damping.hpp"

#include "polygrain/integrate/force_dependence.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/integrator.hpp"
#include "polygrain/integrate/symplectic_euler.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

#include "polygrain/analysis/bagi_strain.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/analysis/contact_statistics.hpp"
#include "polygrain/analysis/contact_stress.hpp"
#include "polygrain/analysis/rigid_point_displacement.hpp"
#include "polygrain/analysis/strain_vector.hpp"

#include "polygrain/boundary/external_contour.hpp"
#include "polygrain/boundary/none.hpp"
#include "polygrain/engine/checkpoint.hpp"
#include "polygrain/engine/contact_record.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/engine/state_hash.hpp"
#include "polygrain/engine/time_step_advisor.hpp"
#include "polygrain/integrate/stability_limits.hpp"

#include "polygrain/protocol/loading_mode.hpp"
#include "polygrain/protocol/stress_increment.hpp"

#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
