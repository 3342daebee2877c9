// SPDX-License-Identifier: MIT
// type_tag<T>(): the name of a type, for checkpoints, which record the scalar type, the law and the integrator that
// wrote them so that a mismatch is reported by name. With RTTI on GCC and Clang it is the demangled typeid name,
// which spells every template argument, defaulted or not ("polygrain::integrate::velocity_verlet<double,
// (polygrain::integrate::force_dependence)0>"): the same in every translation unit. __PRETTY_FUNCTION__ is not: GCC
// prints a class template with its defaulted arguments or without them depending on how the translation unit first
// named it, so one program's two TUs disagreed about one type (found in checkpoint format version 2). Another
// compiler may spell a type differently, so a tag is compared, never parsed.
#pragma once

#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>

#if (defined(__clang__) || defined(__GNUC__)) && (defined(__GXX_RTTI) || defined(__cpp_rtti))
#include <cxxabi.h>
#define POLYGRAIN_TYPE_TAG_DEMANGLE 1
#endif

namespace polygrain::engine::detail {

template <class T>
std::string type_tag() {
#if defined(POLYGRAIN_TYPE_TAG_DEMANGLE)
  char const* const mangled = typeid(T).name();
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> const name(abi::__cxa_demangle(mangled, nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(mangled);
#elif defined(__clang__) || defined(__GNUC__)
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

#undef POLYGRAIN_TYPE_TAG_DEMANGLE
