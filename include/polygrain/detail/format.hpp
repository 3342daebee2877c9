// SPDX-License-Identifier: MIT
// Private: builds error messages from mixed values without pulling <sstream> into every header's callers
// semantics (numbers are printed with round-trip precision, so a message shows the exact offending value).
#pragma once

#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace polygrain::detail {

template <class... Args>
std::string concat(Args const&... args) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  (os << ... << args);
  return os.str();
}

}  // namespace polygrain::detail
