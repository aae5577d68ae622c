#include "clients/tools/flags.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace gazed::tools {

double ParseDouble(const std::string& what, const std::string& text, double min, double max) {
  std::istringstream in(text);
  double value = 0;
  char rest = 0;
  if (!(in >> value) || (in >> rest) || !std::isfinite(value) || value < min || value > max) {
    std::ostringstream message;
    message << what << ": '" << text << "' is not a number in [" << min << ", " << max << "]";
    throw UsageError(message.str());
  }
  return value;
}

int ParseInt(const std::string& what, const std::string& text, int min, int max) {
  std::istringstream in(text);
  double value = 0;
  char rest = 0;
  if (!(in >> value) || (in >> rest) || value != std::floor(value) || value < min || value > max) {
    throw UsageError(what + ": '" + text + "' is not a whole number in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  }
  return static_cast<int>(value);
}

Flags::Flags(const std::vector<std::string>& args, const std::set<std::string>& with_value,
             const std::set<std::string>& switches, Positional positional) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.empty() || arg[0] != '-') {
      if (positional == Positional::kError) throw UsageError("unexpected argument '" + arg + "'");
      rest_.assign(args.begin() + static_cast<long>(i), args.end());
      return;
    }
    const std::string name = arg.rfind("--", 0) == 0 ? arg.substr(2) : "";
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
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : ParseInt("--" + name, it->second, min, max);
}

double Flags::Double(const std::string& name, double fallback, double min, double max) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : ParseDouble("--" + name, it->second, min, max);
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

int RunTool(const char* name, const std::string& usage, int argc, char** argv, const std::set<std::string>& with_value,
            const std::set<std::string>& switches, const std::function<int(const Flags&)>& run,
            Flags::Positional positional) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& arg : args)
    if (arg == "--help" || arg == "-h") {
      std::cout << usage;
      return 0;
    }
  try {
    return run(Flags(args, with_value, switches, positional));
  } catch (const UsageError& error) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", name, error.what(), name);
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", name, error.what());
    return 1;
  }
}

}  // namespace gazed::tools
