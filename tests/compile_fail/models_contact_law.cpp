// SPDX-License-Identifier: MIT
// Control for the compile-fail tests: the same harness must build a valid law, so that the failures above are
// caused by their static_asserts and not by the harness (include paths, flags).
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"

static_assert(polygrain::contact::check_contact_law<polygrain::contact::paper_law<double>>());
static_assert(polygrain::contact::check_contact_law<polygrain::contact::frictionless_law<float>>());
