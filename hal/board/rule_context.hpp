// Shared by the rule files of board_rules.hpp (internal header): the board,
// which of its keys parsed, where errors go, and which thread serves which
// section.
#pragma once

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "hal/board/board_config.hpp"
#include "hal/board/board_error.hpp"
#include "hal/board/parsed_keys.hpp"

namespace navbox::board::rules {

inline std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

/// A function of the board and the thread that serves it.
struct Use {
  std::string_view section;   ///< "imu", "trigger", "filter", "can", "dds"
  std::string_view function;  ///< words for messages
  const std::string* thread;
  bool real_time;
};

class RuleContext {
 public:
  RuleContext(const BoardConfig& c, const ParsedKeys& p, ErrorSink& e) : c_(c), p_(p), e_(e) {}

  SourcePosition where(std::string_view section, std::string_view key = {}) const {
    return c_.source.position(section, key);
  }
  bool ok(std::string_view section, std::string_view key) const { return p_.ok(section, key); }
  void add(SourcePosition at, std::string message) { e_.add(at, std::move(message)); }

  std::vector<Use> uses() const {
    std::vector<Use> u;
    if (c_.imu && ok("imu", "thread")) u.push_back({"imu", "reads the IMU", &c_.imu->thread, true});
    if (c_.trigger && ok("trigger", "thread"))
      u.push_back({"trigger", "captures camera triggers", &c_.trigger->thread, true});
    if (c_.filter && ok("filter", "thread"))
      u.push_back({"filter", "runs the filter", &c_.filter->thread, true});
    if (c_.can && ok("can", "thread"))
      u.push_back({"can", "commands the autopilot (control)", &c_.can->thread, true});
    if (ok("dds", "thread")) u.push_back({"dds", "talks DDS (link)", &c_.dds.thread, false});
    return u;
  }

  const ThreadConfig* thread_of(const Use& u) const { return c_.find_thread(*u.thread); }
  std::string tsec(const ThreadConfig& t) const { return "thread." + t.name; }

 protected:
  const BoardConfig& c_;
  const ParsedKeys& p_;
  ErrorSink& e_;
};

}  // namespace navbox::board::rules
