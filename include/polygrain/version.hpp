// SPDX-License-Identifier: MIT
// The version of these headers: the single source of truth. The top-level CMakeLists.txt reads the three numbers
// below for project(VERSION) and the package's polygrainConfigVersion.cmake, so a source checkout (`-I include`),
// a build tree and an installed tree all carry the same version. To release, change them here and nowhere else.
#pragma once

#define POLYGRAIN_VERSION_MAJOR 0
#define POLYGRAIN_VERSION_MINOR 1
#define POLYGRAIN_VERSION_PATCH 0

#define POLYGRAIN_VERSION_STRINGIFY_(x) #x
#define POLYGRAIN_VERSION_STRINGIFY(x) POLYGRAIN_VERSION_STRINGIFY_(x)
/// "MAJOR.MINOR.PATCH", e.g. "0.1.0".
#define POLYGRAIN_VERSION_STRING                                                             \
  POLYGRAIN_VERSION_STRINGIFY(POLYGRAIN_VERSION_MAJOR)                                       \
  "." POLYGRAIN_VERSION_STRINGIFY(POLYGRAIN_VERSION_MINOR) "." POLYGRAIN_VERSION_STRINGIFY( \
      POLYGRAIN_VERSION_PATCH)
