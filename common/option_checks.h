#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace gazed {

/// True for a vector of numbers with size() and [i], as Eigen's are (not a string). C++17:
/// the files that include Simbody build as C++17 (robot_sim/CMakeLists.txt).
template <class V, class = void>
struct IsIndexableVector : std::false_type {};
template <class V>
struct IsIndexableVector<V, std::void_t<decltype(std::declval<const V&>().size()),
                                        decltype(static_cast<double>(std::declval<const V&>()[0]))>>
    : std::bool_constant<!std::is_convertible_v<const V&, std::string_view>> {};

/// Builds what an options struct's IsValid() reports (the rule, after Ceres: every options
/// struct checks every field): one complaint per offending field, "name value is not
/// range", joined by "; ", e.g. "eye_trajectory_s -1 is not > 0; vor_gain 2 is not in
/// [0, 1.5]". NaN fails every check; infinity fails all but Require().
class OptionChecks {
 public:
  /// Finite and > 0.
  template <class T>
  void Positive(const char* name, T value) {
    if (!(value > 0)) {
      Complain(name, value, "> 0");
    } else if (!std::isfinite(static_cast<double>(value))) {
      Complain(name, value, "finite");
    }
  }
  /// Finite and >= `min`.
  template <class T, class U>
  void AtLeast(const char* name, T value, U min) {
    if (!(value >= min)) {
      Complain(name, value, ">= " + Text(min));
    } else if (!std::isfinite(static_cast<double>(value))) {
      Complain(name, value, "finite");
    }
  }
  /// In [lo, hi].
  template <class T, class U>
  void InRange(const char* name, T value, U lo, U hi) {
    if (!(value >= lo && value <= hi)) Complain(name, value, "in [" + Text(lo) + ", " + Text(hi) + "]");
  }
  void Finite(const char* name, double value) {
    if (!std::isfinite(value)) Complain(name, value, "finite");
  }
  /// Every component finite: a vector or point given as its components, e.g. {p.x, p.y}.
  void FiniteAll(const char* name, std::initializer_list<double> components) {
    for (const double c : components) {
      if (std::isfinite(c)) continue;
      Complain(name, Text(components), "finite");
      return;
    }
  }
  /// Every component of an indexable vector (an Eigen vector) finite.
  template <class V, std::enable_if_t<IsIndexableVector<V>::value, int> = 0>
  void Finite(const char* name, const V& v) {
    for (int i = 0; i < static_cast<int>(v.size()); ++i) {
      if (std::isfinite(static_cast<double>(v[i]))) continue;
      Complain(name, Text(v), "finite");
      return;
    }
  }
  /// "name value is not `range`" unless `ok`: for the ranges the checks above do not cover.
  template <class T>
  void Require(bool ok, const char* name, T value, const std::string& range) {
    if (!ok) Complain(name, value, range);
  }
  /// A complaint the caller words itself.
  void Add(const std::string& complaint) { text_ += (text_.empty() ? "" : "; ") + complaint; }
  /// The complaints of a nested struct's IsValid(), each after "name.".
  template <class S>
  void Nested(const char* name, const S& nested) {
    std::string error;
    if (nested.IsValid(&error)) return;
    for (size_t start = 0; start < error.size();) {
      const size_t end = std::min(error.find("; ", start), error.size());
      Add(std::string(name) + "." + error.substr(start, end - start));
      start = end + 2;
    }
  }
  /// True if no check failed; else false with the complaints in `*error` (if not null).
  bool Done(std::string* error) const {
    if (text_.empty()) return true;
    if (error != nullptr) *error = text_;
    return false;
  }

  /// How a value appears in a complaint.
  template <class T, std::enable_if_t<!IsIndexableVector<T>::value, int> = 0>
  static std::string Text(const T& value) {
    std::ostringstream out;
    out << value;
    return out.str();
  }
  /// A vector or point by its components: "(x, y, z)".
  static std::string Text(std::initializer_list<double> components) {
    std::string text;
    for (const double c : components) text += (text.empty() ? "(" : ", ") + Text(c);
    return text + ")";
  }
  template <class V, std::enable_if_t<IsIndexableVector<V>::value, int> = 0>
  static std::string Text(const V& v) {
    std::string text;
    for (int i = 0; i < static_cast<int>(v.size()); ++i) text += (text.empty() ? "(" : ", ") + Text(static_cast<double>(v[i]));
    return text + ")";
  }

 private:
  template <class T>
  void Complain(const char* name, const T& value, const std::string& range) {
    Add(std::string(name) + " " + Text(value) + " is not " + range);
  }

  std::string text_;
};

}  // namespace gazed
