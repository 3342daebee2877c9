// SPDX-License-Identifier: MIT
// type_tag<T>(): the name of a type as the compiler spells it ("polygrain::contact::paper_law<double>"), for
// checkpoints, which record the scalar type, the law and the integrator that wrote them so that a mismatch is
// reported by name. Taken from __PRETTY_FUNCTION__ (GCC, Clang) or __FUNCSIG__ (MSVC): the same for every build
// with one compiler; another compiler may spell a template differently, so a tag is compared, never parsed.
#pragma once

#include <string>
#include <string_view>

namespace polygrain::engine::detail {

template <class T>
std::string type_tag() {
#if defined(__clang__) || defined(__GNUC__)
  std::string_view const f = __PRETTY_FUNCTION__;  // "... type_tag() [with T = <name>; std::string = ...]"
  std::string_view const key = "T = ";
  auto const begin = f.find(key);
  if (begin == std::string_view::npos) return std::string(f);
  auto const from = begin + key.size();
  auto end = f.find(';', from);
  if (end == std::string_view::npos) end = f.rfind(']');
  return std::string(f.substr(from, end - from));
#elif defined(_MSC_VER)
  std::string_view const f = __FUNCSIG__;  // "... type_tag<<name>>(void)"
  auto const from = f.find("type_tag<") + 9;
  auto const end = f.rfind(">(void)");
  return std::string(f.substr(from, end - from));
#else
  return "unknown type";
#endif
}

}  // namespace polygrain::engine::detail
