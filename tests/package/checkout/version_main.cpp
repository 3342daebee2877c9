// SPDX-License-Identifier: MIT
// Compiled by package.checkout with nothing but `-I include` (and Eigen's include folder): the umbrella header
// must work from a source checkout, without a build or install tree. Prints the headers' version, which the test
// compares with the version CMake read for project().
#include <cstdio>

#include <polygrain/polygrain.hpp>

int main() {
  static_assert(POLYGRAIN_VERSION_MAJOR >= 0 && POLYGRAIN_VERSION_MINOR >= 0 && POLYGRAIN_VERSION_PATCH >= 0);
  std::printf("polygrain %s\n", POLYGRAIN_VERSION_STRING);
  return 0;
}
