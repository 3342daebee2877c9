// SPDX-License-Identifier: MIT
// The error hierarchy of polygrain. Every error says what was wrong, with the offending value, and what was
// expected, so that a user can fix the input without reading the library's source.
#pragma once

#include <stdexcept>
#include <string>

namespace polygrain {

/// Base of every exception polygrain throws.
class error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An argument outside the domain a function accepts (a negative density, nx = 0, a NaN coordinate ...).
class invalid_argument : public error {
 public:
  using error::error;
};

/// A polygon that cannot be a rigid body: fewer than 3 distinct vertices, non-finite coordinates,
/// zero area, non-convex.
class invalid_polygon : public invalid_argument {
 public:
  using invalid_argument::invalid_argument;
};

/// A numerical breakdown the library detected instead of returning wrong numbers.
class numerical_error : public error {
 public:
  using error::error;
};

/// A file that is missing, unreadable, truncated or of the wrong format or version.
class io_error : public error {
 public:
  using error::error;
};

}  // namespace polygrain
