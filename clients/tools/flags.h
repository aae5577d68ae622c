#pragma once

#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gazed::tools {

/// A command-line mistake: the tool prints it with its usage and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `--name value` options and `--switch` flags, for the evaluation tools. Every option
/// the tool does not declare is an error, as is a value that does not parse.
class Flags {
 public:
  /// `with_value` are options taking a value, `switches` take none.
  Flags(const std::vector<std::string>& args, const std::set<std::string>& with_value,
        const std::set<std::string>& switches);

  bool Has(const std::string& name) const { return values_.count(name) != 0; }
  std::string String(const std::string& name, const std::string& fallback) const;
  int Int(const std::string& name, int fallback, int min, int max) const;
  double Double(const std::string& name, double fallback, double min, double max) const;
  /// A comma-separated list.
  std::vector<std::string> List(const std::string& name, const std::vector<std::string>& fallback) const;

 private:
  std::map<std::string, std::string> values_;
};

/// The main() of an evaluation tool: prints `usage` for --help or -h; otherwise parses
/// the flags and returns run(flags), mapping a UsageError to exit code 2 and any other
/// error to 1, each printed as one line "NAME: what".
int RunTool(const char* name, const char* usage, int argc, char** argv, const std::set<std::string>& with_value,
            const std::set<std::string>& switches, const std::function<int(const Flags&)>& run);

}  // namespace gazed::tools
