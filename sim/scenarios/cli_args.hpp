// Command-line options of the form `--name value` and `--flag`, with clear
// errors for unknown options and malformed numbers.
#pragma once

#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace navbox::sim {

class CliArgs {
 public:
  /// `flags` take no value; every other known option takes one.
  CliArgs(int argc, char** argv, int first, const std::set<std::string>& options,
          const std::set<std::string>& flags) {
    for (int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + a + "'");
      const std::string name = a.substr(2);
      if (flags.count(name)) {
        values_[name] = "1";
      } else if (options.count(name)) {
        if (i + 1 >= argc) throw std::invalid_argument("option --" + name + " needs a value");
        values_[name] = argv[++i];
      } else {
        throw std::invalid_argument("unknown option --" + name + " (see --help)");
      }
    }
  }

  [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) != 0; }
  [[nodiscard]] std::string text(const std::string& name, const std::string& fallback = "") const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  [[nodiscard]] double number(const std::string& name, double fallback) const {
    auto it = values_.find(name);
    if (it == values_.end()) return fallback;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0') {
      throw std::invalid_argument("option --" + name + " expects a number, got '" + it->second + "'");
    }
    return v;
  }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace navbox::sim
