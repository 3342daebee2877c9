// SPDX-License-Identifier: MIT
// report: the result of a conformance kit (integrators, contact laws): a list of named checks,
// each passed or failed with a message carrying the measured numbers. Framework-agnostic: wrap it in Catch2,
// GoogleTest or a plain main with `INFO(r.summary()); REQUIRE(r);`.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace polygrain::testing {

/// Outcome of a conformance kit. Checks are kept in the order they ran, so summary() reads like a log.
class report {
 public:
  /// One check: a stable snake_case name (e.g. "convergence_order"), whether it passed, and what was measured
  /// against what was expected ("measured p = 1.98 (x), 1.99 (theta); declared order 2, tolerance 0.3").
  struct entry {
    std::string name;
    bool passed = false;
    std::string message;
  };

  report() = default;
  /// `subject` names what was checked (e.g. "integrator gear<5>"); it heads summary().
  explicit report(std::string subject) : m_subject(std::move(subject)) {}

  void add(std::string name, bool passed, std::string message) {
    m_entries.push_back(entry{std::move(name), passed, std::move(message)});
  }
  /// A check that does not apply (e.g. energy drift of a non-symplectic method); it counts as passed.
  void add_skipped(std::string name, std::string const& reason) {
    m_entries.push_back(entry{std::move(name), true, "skipped: " + reason});
  }

  /// True when every check passed (an empty report passes).
  bool passed() const noexcept {
    for (auto const& e : m_entries)
      if (!e.passed) return false;
    return true;
  }
  explicit operator bool() const noexcept { return passed(); }

  std::string const& subject() const noexcept { return m_subject; }
  std::vector<entry> const& entries() const noexcept { return m_entries; }
  std::size_t size() const noexcept { return m_entries.size(); }
  std::size_t failures() const noexcept {
    std::size_t n = 0;
    for (auto const& e : m_entries) n += e.passed ? 0 : 1;
    return n;
  }
  /// The entry called `name`, or nullptr (lets a test assert on one check: `r.find("determinism")->passed`).
  entry const* find(std::string const& name) const noexcept {
    for (auto const& e : m_entries)
      if (e.name == name) return &e;
    return nullptr;
  }

  /// One line per check, "PASS name: message" or "FAIL name: message", under a header line with the subject
  /// and the failure count.
  std::string summary() const {
    std::string s = m_subject.empty() ? std::string("conformance report") : m_subject;
    s += ": " + std::to_string(m_entries.size() - failures()) + "/" + std::to_string(m_entries.size()) +
         " checks passed\n";
    for (auto const& e : m_entries) {
      s += e.passed ? "  PASS " : "  FAIL ";
      s += e.name;
      if (!e.message.empty()) s += ": " + e.message;
      s += '\n';
    }
    return s;
  }

 private:
  std::string m_subject;
  std::vector<entry> m_entries;
};

}  // namespace polygrain::testing
