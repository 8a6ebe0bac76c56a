// Reads the typed values of one section of a board file (or of a vehicle
// file, rt_core/control/vehicle_file.cpp), a TOML table: strings, integers
// (no float where an integer belongs), finite numbers (with or without a
// range), booleans, words from a fixed set, arrays. Each key the reader is asked for becomes a
// known key; finish() then reports every other key of the table as unknown, with a did-you-mean. A
// value of the wrong type is reported with the type it has and the unit the key name gives
// ('speed_hz' -> Hz), so that "2MHz" gets "units belong in the key name".
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hal/board/board_config.hpp"
#include "hal/board/board_error.hpp"

namespace navbox::board {

enum class Need : std::uint8_t { kRequired, kOptional };

/// Bounds of a number key; an open bound excludes its value ((0, 1]: 0 < x <= 1).
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;
  bool max_open = false;
};

template <typename E>
struct Word {
  std::string_view word;
  E value;
};

class SectionReader {
 public:
  /// name: "imu", "thread.imu", as messages write it.
  SectionReader(std::string name, const toml::table& table, ErrorSink& errors, SourceMap& source);

  [[nodiscard]] std::optional<std::string> text(std::string_view key, Need need);
  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view key, Need need,
                                                    std::int64_t min, std::int64_t max);
  /// A finite number, integer or float (no range check: the rules check meaning).
  [[nodiscard]] std::optional<double> number(std::string_view key, Need need);
  /// A finite number inside range ("'kp_per_s2 = -1' in [x] is out of range (0, 100]").
  [[nodiscard]] std::optional<double> number(std::string_view key, Need need, const Range& range);
  /// true or false (TOML booleans only: "yes", 1 and "true" are refused).
  [[nodiscard]] std::optional<bool> boolean(std::string_view key, Need need);
  /// An integer CPU index 0..1023, or "any" (returned as -1).
  [[nodiscard]] std::optional<int> cpu(std::string_view key, Need need);
  /// Array of distinct integers in [min, max]; [] is the empty list.
  [[nodiscard]] std::optional<std::vector<std::int64_t>> integer_list(std::string_view key,
                                                                      Need need, std::int64_t min,
                                                                      std::int64_t max);
  /// Array of exactly `count` finite numbers (a vector, a quaternion).
  [[nodiscard]] std::optional<std::vector<double>> numbers(std::string_view key, Need need,
                                                           std::size_t count);
  /// Array of names without spaces; [] is the empty list.
  [[nodiscard]] std::optional<std::vector<std::string>> text_list(std::string_view key, Need need);

  template <typename E>
  [[nodiscard]] std::optional<E> word(std::string_view key, Need need,
                                      std::span<const Word<E>> words) {
    const auto given = text(key, need);
    if (!given) return std::nullopt;
    std::vector<std::string_view> names;
    for (const Word<E>& w : words) {
      if (w.word == *given) return w.value;
      names.push_back(w.word);
    }
    bad_word(key, *given, names);
    return std::nullopt;
  }

  [[nodiscard]] bool has(std::string_view key) const;
  /// Position of the key's value, or of the table header if the key is absent.
  [[nodiscard]] SourcePosition where(std::string_view key) const;
  [[nodiscard]] const std::string& name() const { return name_; }
  /// Marks a key as known without reading it (a key that is reported as not allowed).
  void known(std::string_view key);
  /// Reports every key that no reader call asked for.
  void finish();

 private:
  const toml::node* entry(std::string_view key, Need need);
  void bad_word(std::string_view key, const std::string& given,
                std::span<const std::string_view> names);
  void bad_type(std::string_view key, const toml::node& value, std::string_view expected,
                std::string_view got);
  [[nodiscard]] std::string setting(std::string_view key, const toml::node& value) const;

  std::string name_;
  const toml::table& table_;
  ErrorSink& errors_;
  SourceMap& source_;
  std::vector<std::string> known_;
};

/// Human name of the unit a key's suffix gives: "Hz" for '_hz', "seconds" for '_s', ...; "" if
/// none.
[[nodiscard]] std::string_view unit_of_key(std::string_view key);

}  // namespace navbox::board
