#include "tools/flags.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace gazed::tools {

Flags::Flags(const std::vector<std::string>& args, const std::set<std::string>& with_value,
             const std::set<std::string>& switches) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    const std::string name = arg.substr(2);
    if (switches.count(name)) {
      values_[name] = "";
    } else if (with_value.count(name)) {
      if (i + 1 == args.size()) throw UsageError(arg + " needs a value");
      values_[name] = args[++i];
    } else {
      throw UsageError("unknown option '" + arg + "'");
    }
  }
}

std::string Flags::String(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

int Flags::Int(const std::string& name, int fallback, int min, int max) const {
  const double value = Double(name, fallback, min, max);
  if (value != std::floor(value)) throw UsageError("--" + name + ": '" + String(name, "") + "' is not an integer");
  return static_cast<int>(value);
}

double Flags::Double(const std::string& name, double fallback, double min, double max) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  std::istringstream in(it->second);
  double value = 0;
  char rest = 0;
  if (!(in >> value) || (in >> rest) || !std::isfinite(value) || value < min || value > max) {
    std::ostringstream range;
    range << "[" << min << ", " << max << "]";
    throw UsageError("--" + name + ": '" + it->second + "' is not a number in " + range.str());
  }
  return value;
}

std::vector<std::string> Flags::List(const std::string& name, const std::vector<std::string>& fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  std::vector<std::string> items;
  std::istringstream in(it->second);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  if (items.empty()) throw UsageError("--" + name + " needs at least one name");
  return items;
}

int RunTool(const char* name, const char* usage, int argc, char** argv, const std::set<std::string>& with_value,
            const std::set<std::string>& switches, const std::function<int(const Flags&)>& run) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& arg : args)
    if (arg == "--help" || arg == "-h") {
      std::cout << usage;
      return 0;
    }
  try {
    return run(Flags(args, with_value, switches));
  } catch (const UsageError& error) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", name, error.what(), name);
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", name, error.what());
    return 1;
  }
}

}  // namespace gazed::tools
