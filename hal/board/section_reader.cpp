// Typed value reading of board-file sections (see section_reader.hpp).
#include "hal/board/section_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "hal/board/did_you_mean.hpp"

namespace navbox::board {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::optional<std::int64_t> parse_integer(std::string_view s) {
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  if (ec != std::errc{} || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> parse_number(std::string_view s) {
  double v = 0.0;
  const auto [ptr, ec] =
      std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec != std::errc{} || ptr != s.data() + s.size() || s.empty() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

/// "2MHz", "10 ms", "256k": a number followed by letters.
bool looks_like_number_with_unit(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  const std::size_t digits_start = i;
  while (i < s.size() && ((s[i] >= '0' && s[i] <= '9') || s[i] == '.')) ++i;
  if (i == digits_start) return false;
  while (i < s.size() && s[i] == ' ') ++i;
  return i < s.size() && std::isalpha(static_cast<unsigned char>(s[i])) != 0;
}

std::vector<std::string_view> split_list(std::string_view s) {
  std::vector<std::string_view> items;
  std::size_t pos = 0;
  while (true) {
    const auto comma = s.find(',', pos);
    items.push_back(trim(
        s.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos)));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return items;
}

}  // namespace

std::string_view unit_of_key(std::string_view key) {
  struct Suffix {
    std::string_view suffix, unit;
  };
  static constexpr Suffix kSuffixes[] = {
      {"_hz", "Hz"},          {"_bps", "bit/s"}, {"_us", "microseconds"},
      {"_ns", "nanoseconds"}, {"_s", "seconds"}, {"_bytes", "bytes"},
      {"_mps2", "m/s^2"},     {"_mps", "m/s"},   {"_m", "metres"},
  };
  for (const Suffix& s : kSuffixes) {
    if (key.ends_with(s.suffix)) return s.unit;
  }
  return {};
}

SectionReader::SectionReader(const ConfSection& section, ErrorSink& errors, SourceMap& source)
    : section_(section), errors_(errors), source_(source) {
  source_.set(section_.name, {}, section_.line);
  for (const ConfEntry& e : section_.entries) source_.set(section_.name, e.key, e.line);
}

void SectionReader::known(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}

const ConfEntry* SectionReader::entry(std::string_view key, Need need) {
  known(key);
  for (const ConfEntry& e : section_.entries) {
    if (e.key == key) return &e;
  }
  if (need == Need::kRequired) {
    errors_.add(section_.line, "missing key '" + std::string(key) + "' in [" + section_.name + "]");
  }
  return nullptr;
}

bool SectionReader::has(std::string_view key) const {
  return std::any_of(section_.entries.begin(), section_.entries.end(),
                     [&](const ConfEntry& e) { return e.key == key; });
}

int SectionReader::line(std::string_view key) const {
  for (const ConfEntry& e : section_.entries) {
    if (e.key == key) return e.line;
  }
  return section_.line;
}

void SectionReader::bad_value(const ConfEntry& e, std::string_view expected) {
  std::string message = "'" + e.key + " = " + e.value + "' in [" + section_.name + "]: expected " +
                        std::string(expected);
  const std::string_view unit = unit_of_key(e.key);
  if (!unit.empty()) message += " in " + std::string(unit);
  if (looks_like_number_with_unit(e.value)) {
    message += "; units belong in the key name, write the plain number";
  }
  errors_.add(e.line, std::move(message));
}

void SectionReader::bad_word(const ConfEntry& e, std::span<const std::string_view> names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", "));
    list += names[i];
  }
  errors_.add(e.line, "unknown value '" + e.value + "' for '" + e.key + "' in [" + section_.name +
                          "]: expected " + list + did_you_mean(e.value, names));
}

std::optional<std::string> SectionReader::text(std::string_view key, Need need) {
  const ConfEntry* e = entry(key, need);
  if (!e) return std::nullopt;
  return e->value;
}

std::optional<std::int64_t> SectionReader::integer(std::string_view key, Need need,
                                                   std::int64_t min, std::int64_t max) {
  const ConfEntry* e = entry(key, need);
  if (!e) return std::nullopt;
  const auto v = parse_integer(e->value);
  if (!v) {
    bad_value(*e, "an integer");
    return std::nullopt;
  }
  if (*v < min || *v > max) {
    errors_.add(e->line, "'" + e->key + " = " + e->value + "' in [" + section_.name +
                             "] is out of range " + std::to_string(min) + ".." +
                             std::to_string(max));
    return std::nullopt;
  }
  return v;
}

std::optional<double> SectionReader::number(std::string_view key, Need need) {
  const ConfEntry* e = entry(key, need);
  if (!e) return std::nullopt;
  const auto v = parse_number(e->value);
  if (!v) {
    bad_value(*e, "a decimal number");
    return std::nullopt;
  }
  return v;
}

std::optional<int> SectionReader::cpu(std::string_view key, Need need) {
  const ConfEntry* e = entry(key, need);
  if (!e) return std::nullopt;
  if (e->value == "any") return -1;
  const auto v = parse_integer(e->value);
  if (!v || *v < 0 || *v > 1023) {
    bad_value(*e, "a CPU index (0, 1, ...) or 'any'");
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

std::optional<std::vector<std::int64_t>> SectionReader::integer_list(std::string_view key,
                                                                     Need need, std::int64_t min,
                                                                     std::int64_t max) {
  const ConfEntry* e = entry(key, need);
  if (!e) return std::nullopt;
  std::vector<std::int64_t> values;
  if (e->value == "none") return values;
  for (const std::string_view item : split_list(e->value)) {
    const auto v = parse_integer(item);
    if (!v || *v < min || *v > max) {
      bad_value(*e, "a comma list of integers " + std::to_string(min) + ".." + std::to_string(max) +
                        " or 'none'");
      return std::nullopt;
    }
    if (std::find(values.begin(), values.end(), *v) != values.end()) {
      errors_.add(e->line, "'" + e->key + "' in [" + section_.name + "] lists " +
                               std::to_string(*v) + " twice");
      return std::nullopt;
    }
    values.push_back(*v);
  }
  return values;
}

std::optional<std::vector<double>> SectionReader::numbers(std::string_view key, Need need,
                                                          std::size_t count) {
  const ConfEntry* e = entry(key, need);
  if (!e) return std::nullopt;
  std::vector<double> values;
  for (const std::string_view item : split_list(e->value)) {
    const auto v = parse_number(item);
    if (!v) {
      bad_value(*e, "a comma list of " + std::to_string(count) + " decimal numbers");
      return std::nullopt;
    }
    values.push_back(*v);
  }
  if (values.size() != count) {
    errors_.add(e->line, "'" + e->key + "' in [" + section_.name + "] needs " +
                             std::to_string(count) + " comma-separated numbers, got " +
                             std::to_string(values.size()));
    return std::nullopt;
  }
  return values;
}

std::optional<std::vector<std::string>> SectionReader::text_list(std::string_view key, Need need) {
  const ConfEntry* e = entry(key, need);
  if (!e) return std::nullopt;
  std::vector<std::string> values;
  if (e->value == "none") return values;
  for (const std::string_view item : split_list(e->value)) {
    if (item.empty() || item.find_first_of(" \t") != std::string_view::npos) {
      bad_value(*e, "a comma list of names without spaces, or 'none'");
      return std::nullopt;
    }
    values.emplace_back(item);
  }
  return values;
}

void SectionReader::finish() {
  for (const ConfEntry& e : section_.entries) {
    if (std::find(known_.begin(), known_.end(), e.key) != known_.end()) continue;
    errors_.add(e.line, "unknown key '" + e.key + "' in [" + section_.name + "]" +
                            did_you_mean(e.key, known_));
  }
}

}  // namespace navbox::board
