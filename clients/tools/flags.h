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

/// `text` as a finite number in [min, max]. @throws UsageError naming `what` (e.g. "--timeout").
double ParseDouble(const std::string& what, const std::string& text, double min, double max);
/// `text` as a whole number in [min, max]. @throws UsageError naming `what`.
int ParseInt(const std::string& what, const std::string& text, int min, int max);

/// `--name value` options and `--switch` flags, shared by the command-line tools
/// (gazectl, sim-snapshot, bu-generate, flattrack-eval). Every option the tool does not
/// declare is an error, as is a value that does not parse.
class Flags {
 public:
  /// What an argument that is not an option (does not start with '-') means.
  enum class Positional {
    kError,  ///< a mistake
    kStop,   ///< the end of the options: it and everything after it are rest()
  };

  /// `with_value` are options taking a value, `switches` take none.
  Flags(const std::vector<std::string>& args, const std::set<std::string>& with_value,
        const std::set<std::string>& switches, Positional positional = Positional::kError);

  bool Has(const std::string& name) const { return values_.count(name) != 0; }
  std::string String(const std::string& name, const std::string& fallback) const;
  int Int(const std::string& name, int fallback, int min, int max) const;
  double Double(const std::string& name, double fallback, double min, double max) const;
  /// A comma-separated list.
  std::vector<std::string> List(const std::string& name, const std::vector<std::string>& fallback) const;
  /// With Positional::kStop, the first argument that is not an option and all after it.
  const std::vector<std::string>& rest() const { return rest_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> rest_;
};

/// The main() of a tool: prints `usage` for --help or -h anywhere; otherwise parses the
/// flags and returns run(flags), mapping a UsageError to exit code 2 and any other error
/// to 1, each printed as one line "NAME: what".
int RunTool(const char* name, const std::string& usage, int argc, char** argv, const std::set<std::string>& with_value,
            const std::set<std::string>& switches, const std::function<int(const Flags&)>& run,
            Flags::Positional positional = Flags::Positional::kError);

}  // namespace gazed::tools
