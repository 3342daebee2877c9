// SPDX-License-Identifier: MIT
// Harness of the docs code blocks marked `<!-- doc-test: my_integrator -->`: the block stands at namespace
// scope, where `my_integrator` names an integrator (the library's velocity Verlet stands in for the user's),
// and may define Catch2 test cases (the block's `#include "catch.hpp"`; Catch2's main runs them).
#include <polygrain/polygrain.hpp>

using my_integrator = polygrain::integrate::velocity_verlet<double>;

// [snippet]

#if !defined(CATCH_VERSION_MAJOR) && !defined(CATCH_CONFIG_MAIN)
int main() { return 0; }
#endif
