// Typed value reading of board-file sections (see section_reader.hpp).
#include "hal/board/section_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "hal/board/did_you_mean.hpp"
#include "hal/board/toml_node.hpp"

namespace navbox::board {
namespace {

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

/// A finite integer or float.
std::optional<double> finite_number(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) {
    if (std::isfinite(f->get())) return f->get();
  }
  return std::nullopt;
}

/// What a value is, for "expected ..., got <what>": its type, or "nan"/"inf" for such a float.
std::string what_it_is(const toml::node& node) {
  if (const auto* f = node.as_floating_point(); f && !std::isfinite(f->get())) {
    return toml_text(node);
  }
  return std::string(type_words(node));
}

/// "<what> as element <k + 1>", for a bad element k of an array.
std::string element_words(std::string_view what, std::size_t k) {
  return std::string(what) + " as element " + std::to_string(k + 1);
}

std::string range_text(std::int64_t min, std::int64_t max) {
  return std::to_string(min) + ".." + std::to_string(max);
}

std::string range_text(const Range& r) {
  return std::string(r.min_open ? "(" : "[") + number_text(r.min) + ", " + number_text(r.max) +
         (r.max_open ? ")" : "]");
}

bool inside(double v, const Range& r) {
  return (r.min_open ? v > r.min : v >= r.min) && (r.max_open ? v < r.max : v <= r.max);
}

}  // namespace

std::string_view unit_of_key(std::string_view key) {
  struct Suffix {
    std::string_view suffix, unit;
  };
  static constexpr Suffix kSuffixes[] = {
      {"_hz", "Hz"},        {"_bps", "bit/s"},   {"_us", "microseconds"}, {"_ns", "nanoseconds"},
      {"_s", "seconds"},    {"_bytes", "bytes"}, {"_mps2", "m/s^2"},      {"_mps", "m/s"},
      {"_per_s2", "1/s^2"}, {"_per_s", "1/s"},   {"_per_m", "1/m"},       {"_m", "metres"},
      {"_kg", "kg"},        {"_n", "newtons"},   {"_radps", "rad/s"},     {"_rad", "radians"},
  };
  for (const Suffix& s : kSuffixes) {
    if (key.ends_with(s.suffix)) return s.unit;
  }
  return {};
}

SectionReader::SectionReader(std::string name, const toml::table& table, ErrorSink& errors,
                             SourceMap& source)
    : name_(std::move(name)), table_(table), errors_(errors), source_(source) {
  source_.set(name_, {}, position_of(table_.source()));
  for (const auto& [key, value] : table_)
    source_.set(name_, key.str(), position_of(value.source()));
}

void SectionReader::known(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

const toml::node* SectionReader::entry(std::string_view key, Need need) {
  known(key);
  if (const toml::node* node = table_.get(key)) return node;
  if (need == Need::kRequired) {
    errors_.add(position_of(table_.source()),
                "missing key '" + std::string(key) + "' in [" + name_ + "]");
  }
  return nullptr;
}

bool SectionReader::has(std::string_view key) const { return table_.contains(key); }

SourcePosition SectionReader::where(std::string_view key) const {
  if (const toml::node* node = table_.get(key)) return position_of(node->source());
  return position_of(table_.source());
}

std::string SectionReader::setting(std::string_view key, const toml::node& value) const {
  return "'" + std::string(key) + " = " + toml_text(value) + "' in [" + name_ + "]";
}

void SectionReader::bad_type(std::string_view key, const toml::node& value,
                             std::string_view expected, std::string_view got) {
  std::string message = setting(key, value) + ": expected " + std::string(expected);
  const std::string_view unit = unit_of_key(key);
  if (!unit.empty()) message += " in " + std::string(unit);
  message += ", got " + std::string(got);
  const toml::node* shown = &value;
  if (const auto* a = value.as_array()) {
    const auto text_item = std::find_if(a->begin(), a->end(), [](const toml::node& n) {
      return n.is_string() && looks_like_number_with_unit(n.as_string()->get());
    });
    if (text_item != a->end()) shown = &*text_item;
  }
  if (const auto* s = shown->as_string(); s && looks_like_number_with_unit(s->get())) {
    message += "; units belong in the key name, write the plain number";
  } else if (value.is_string() && expected.find("an integer") != std::string_view::npos) {
    message += " (a number has no quotes)";
  }
  errors_.add(position_of(value.source()), std::move(message));
}

void SectionReader::bad_word(std::string_view key, const std::string& given,
                             std::span<const std::string_view> names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", "));
    list += names[i];
  }
  errors_.add(where(key), "unknown value '" + given + "' for '" + std::string(key) + "' in [" +
                              name_ + "]: expected " + list + did_you_mean(given, names));
}

std::optional<std::string> SectionReader::text(std::string_view key, Need need) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  if (const auto* s = node->as_string()) return s->get();
  bad_type(key, *node, "a string in quotes", type_words(*node));
  return std::nullopt;
}

std::optional<std::int64_t> SectionReader::integer(std::string_view key, Need need,
                                                   std::int64_t min, std::int64_t max) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  const auto* i = node->as_integer();
  if (!i) {
    bad_type(key, *node, "an integer", what_it_is(*node));
    return std::nullopt;
  }
  if (i->get() < min || i->get() > max) {
    errors_.add(position_of(node->source()),
                setting(key, *node) + " is out of range " + range_text(min, max));
    return std::nullopt;
  }
  return i->get();
}

std::optional<double> SectionReader::number(std::string_view key, Need need) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  const auto v = finite_number(*node);
  if (!v) bad_type(key, *node, "a decimal number", what_it_is(*node));
  return v;
}

std::optional<double> SectionReader::number(std::string_view key, Need need, const Range& range) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  const auto v = finite_number(*node);
  if (!v) {
    bad_type(key, *node, "a decimal number", what_it_is(*node));
    return std::nullopt;
  }
  if (!inside(*v, range)) {
    std::string message = setting(key, *node) + " is out of range " + range_text(range);
    if (const std::string_view unit = unit_of_key(key); !unit.empty())
      message += " " + std::string(unit);
    errors_.add(position_of(node->source()), std::move(message));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> SectionReader::boolean(std::string_view key, Need need) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  if (const auto* b = node->as_boolean()) return b->get();
  std::string message = setting(key, *node) + ": expected true or false, got " + what_it_is(*node);
  if (node->is_string()) message += " (a boolean has no quotes)";
  errors_.add(position_of(node->source()), std::move(message));
  return std::nullopt;
}

std::optional<int> SectionReader::cpu(std::string_view key, Need need) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  if (const auto* s = node->as_string(); s && s->get() == "any") return -1;
  const auto* i = node->as_integer();
  if (!i || i->get() < 0 || i->get() > 1023) {
    bad_type(key, *node, "a CPU index (0, 1, ...) or \"any\"",
             i ? "an integer out of range 0..1023" : what_it_is(*node));
    return std::nullopt;
  }
  return static_cast<int>(i->get());
}

std::optional<std::vector<std::int64_t>> SectionReader::integer_list(std::string_view key,
                                                                     Need need, std::int64_t min,
                                                                     std::int64_t max) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  const std::string expected = "an array of integers " + range_text(min, max) + " ([] for none)";
  const auto* array = node->as_array();
  if (!array) {
    bad_type(key, *node, expected, type_words(*node));
    return std::nullopt;
  }
  std::vector<std::int64_t> values;
  for (std::size_t k = 0; k < array->size(); ++k) {
    const toml::node& item = *array->get(k);
    const auto* i = item.as_integer();
    if (!i || i->get() < min || i->get() > max) {
      bad_type(key, *node, expected,
               element_words(i ? toml_text(item) + " (out of range)" : what_it_is(item), k));
      return std::nullopt;
    }
    if (std::find(values.begin(), values.end(), i->get()) != values.end()) {
      errors_.add(position_of(node->source()), "'" + std::string(key) + "' in [" + name_ +
                                                   "] lists " + std::to_string(i->get()) +
                                                   " twice");
      return std::nullopt;
    }
    values.push_back(i->get());
  }
  return values;
}

std::optional<std::vector<double>> SectionReader::numbers(std::string_view key, Need need,
                                                          std::size_t count) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  const std::string expected = "an array of " + std::to_string(count) + " decimal numbers";
  const auto* array = node->as_array();
  if (!array) {
    bad_type(key, *node, expected, type_words(*node));
    return std::nullopt;
  }
  std::vector<double> values;
  for (std::size_t k = 0; k < array->size(); ++k) {
    const toml::node& item = *array->get(k);
    const auto v = finite_number(item);
    if (!v) {
      bad_type(key, *node, expected, element_words(what_it_is(item), k));
      return std::nullopt;
    }
    values.push_back(*v);
  }
  if (values.size() != count) {
    errors_.add(position_of(node->source()), "'" + std::string(key) + "' in [" + name_ +
                                                 "] needs an array of " + std::to_string(count) +
                                                 " numbers, got " + std::to_string(values.size()));
    return std::nullopt;
  }
  return values;
}

std::optional<std::vector<std::string>> SectionReader::text_list(std::string_view key, Need need) {
  const toml::node* node = entry(key, need);
  if (!node) return std::nullopt;
  constexpr std::string_view kExpected = "an array of names without spaces ([] for none)";
  const auto* array = node->as_array();
  if (!array) {
    bad_type(key, *node, kExpected, type_words(*node));
    return std::nullopt;
  }
  std::vector<std::string> values;
  for (std::size_t k = 0; k < array->size(); ++k) {
    const toml::node& item = *array->get(k);
    const auto* s = item.as_string();
    if (!s || s->get().empty() || s->get().find_first_of(" \t") != std::string::npos) {
      bad_type(key, *node, kExpected,
               element_words(s ? "a name with a space, or empty," : what_it_is(item), k));
      return std::nullopt;
    }
    values.push_back(s->get());
  }
  return values;
}

void SectionReader::finish() {
  const std::vector<std::string_view> candidates(known_.begin(), known_.end());
  for (const auto& [key, value] : table_) {
    if (std::find(known_.begin(), known_.end(), key.str()) != known_.end()) continue;
    errors_.add(position_of(key.source()), "unknown key '" + std::string(key.str()) + "' in [" +
                                               name_ + "]" + did_you_mean(key.str(), candidates));
  }
}

}  // namespace navbox::board
