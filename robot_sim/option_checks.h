#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Core>

namespace gazed::sim {

/// Builds what an options struct's IsValid() reports (the rule, after Ceres: every options
/// struct checks every field): one complaint per offending field, "name value is not
/// range", joined by "; ", e.g. "eye_trajectory_s -1 is not > 0; vor_gain 2 is not in
/// [0, 1.5]". NaN fails every check; infinity fails all but Require().
/// (The libraries do not include each other, scripts/check_layering.sh: tracking/,
/// headpose/ and robot_sim/ each keep this same class.)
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
  void Finite(const char* name, const Eigen::Vector3d& v) {
    if (!v.allFinite()) Complain(name, Text(v), "finite");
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
  template <class T>
  static std::string Text(const T& value) {
    std::ostringstream out;
    out << value;
    return out.str();
  }
  static std::string Text(const Eigen::Vector3d& v) {
    return "(" + Text(v.x()) + ", " + Text(v.y()) + ", " + Text(v.z()) + ")";
  }

 private:
  template <class T>
  void Complain(const char* name, const T& value, const std::string& range) {
    Add(std::string(name) + " " + Text(value) + " is not " + range);
  }

  std::string text_;
};

}  // namespace gazed::sim
