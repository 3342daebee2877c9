// SPDX-License-Identifier: MIT
// boundary::none: no boundary driver. The sample is free; a scene with it compiles no boundary code at all.
#pragma once

namespace polygrain::boundary {

/// Implements none of the optional boundary hooks (begin_step, add_forces); see docs/concepts/boundary_driver.md.
struct none {};

}  // namespace polygrain::boundary
