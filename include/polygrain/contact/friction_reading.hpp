// SPDX-License-Identifier: MIT
// friction_reading: which reading of the paper's Eq. (friction) the Cundall–Strack spring implements
// (docs/model.md §1.4, erratum 14). The default is the return mapping; the literal Θ-gate exists so that its
// effect on the measured responses can be checked (examples/h0_checks.cpp), not as a recommended model.
#pragma once

namespace polygrain::contact {

/// The paper writes Δx_t = ∫ v_t Θ(μ f_n^e − |f_t^e|) dt' (Eq. friction). Two discrete readings:
enum class friction_reading : unsigned char {
  /// Δx_t ← Δx_t + v_t·dt, then clamped back to μF_n^e/kt: a sliding contact unloads as soon as v_t reverses
  /// (the default; docs/model.md erratum 14).
  return_mapping,
  /// The literal Θ-gate: Δx_t integrates v_t·dt only while kt|Δx_t| < μF_n^e; at or beyond the cap it is held
  /// there (clamped to a cap that shrank) and does not unload when v_t reverses (contact/cundall_strack.hpp).
  theta_gate,
};

}  // namespace polygrain::contact
