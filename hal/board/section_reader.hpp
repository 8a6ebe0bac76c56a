// Reads the typed values of one board-file section: strict integers, finite
// decimals, words from a fixed set, comma lists. Each key the reader is asked
// for becomes a known key; finish() then reports every other key of the
// section as unknown, with a did-you-mean. A value of the wrong type is
// reported with the unit the key name gives ('speed_hz' -> Hz), so that
// "2MHz" gets "units belong in the key name".
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hal/board/board_config.hpp"
#include "hal/board/board_error.hpp"
#include "hal/board/conf_file.hpp"

namespace navbox::board {

enum class Need : std::uint8_t { kRequired, kOptional };

template <typename E>
struct Word {
  std::string_view word;
  E value;
};

class SectionReader {
 public:
  SectionReader(const ConfSection& section, ErrorSink& errors, SourceMap& source);

  [[nodiscard]] std::optional<std::string> text(std::string_view key, Need need);
  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view key, Need need,
                                                    std::int64_t min, std::int64_t max);
  /// A finite decimal number (no range check: the rules check meaning).
  [[nodiscard]] std::optional<double> number(std::string_view key, Need need);
  /// An integer CPU index 0..1023, or 'any' (returned as -1).
  [[nodiscard]] std::optional<int> cpu(std::string_view key, Need need);
  /// Comma list of integers in [min, max], or 'none' (empty).
  [[nodiscard]] std::optional<std::vector<std::int64_t>> integer_list(std::string_view key,
                                                                      Need need, std::int64_t min,
                                                                      std::int64_t max);
  /// Comma list of exactly `count` finite decimal numbers (a vector, a quaternion).
  [[nodiscard]] std::optional<std::vector<double>> numbers(std::string_view key, Need need,
                                                           std::size_t count);
  /// Comma list of words, or 'none' (empty).
  [[nodiscard]] std::optional<std::vector<std::string>> text_list(std::string_view key, Need need);

  template <typename E>
  [[nodiscard]] std::optional<E> word(std::string_view key, Need need,
                                      std::span<const Word<E>> words) {
    const ConfEntry* e = entry(key, need);
    if (!e) return std::nullopt;
    std::vector<std::string_view> names;
    for (const Word<E>& w : words) {
      if (w.word == e->value) return w.value;
      names.push_back(w.word);
    }
    bad_word(*e, names);
    return std::nullopt;
  }

  [[nodiscard]] bool has(std::string_view key) const;
  /// Line of the key, or of the section header if the key is absent.
  [[nodiscard]] int line(std::string_view key) const;
  [[nodiscard]] const std::string& name() const { return section_.name; }
  [[nodiscard]] int section_line() const { return section_.line; }
  /// Marks a key as known without reading it (a key that is reported as not allowed).
  void known(std::string_view key);
  /// Reports every key that no reader call asked for.
  void finish();

 private:
  const ConfEntry* entry(std::string_view key, Need need);
  void bad_word(const ConfEntry& e, std::span<const std::string_view> names);
  void bad_value(const ConfEntry& e, std::string_view expected);

  const ConfSection& section_;
  ErrorSink& errors_;
  SourceMap& source_;
  std::vector<std::string_view> known_;
};

/// Human name of the unit a key's suffix gives: "Hz" for '_hz', "seconds" for '_s', ...; "" if
/// none.
[[nodiscard]] std::string_view unit_of_key(std::string_view key);

}  // namespace navbox::board
