// SPDX-License-Identifier: MIT
// Harness of the docs code blocks marked `<!-- doc-test: main -->`: the block is the body of main(), with the
// umbrella header and the common standard headers included. Self-contained blocks use it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <polygrain/polygrain.hpp>

int main() {
// [snippet]
  return 0;
}
