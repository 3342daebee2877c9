// SPDX-License-Identifier: MIT
// empty_history: the history_type of a law or law part that keeps no per-contact state. A composite law
// whose parts all use it has an empty history itself, so contact_table stores 0 bytes per contact for it.
#pragma once

namespace polygrain::contact {

/// No per-contact state. Trivially copyable and empty: `std::is_empty_v<empty_history>` holds.
struct empty_history {};

}  // namespace polygrain::contact
