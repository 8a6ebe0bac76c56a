// What board-file messages say about a toml++ node: where it is, what type it
// has in words ("a string", "an array") and its value written as TOML
// ("\"2MHz\"", "[0.1, 0, 0]"), so that a message quotes the line to fix.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <string_view>

#include "hal/board/source_position.hpp"

namespace navbox::board {

[[nodiscard]] SourcePosition position_of(const toml::source_region& region);
[[nodiscard]] std::string_view type_words(const toml::node& node);
[[nodiscard]] std::string toml_text(const toml::node& node);
/// A number as messages write it (12 significant digits: 0.3, 33.354, 1e-09).
[[nodiscard]] std::string number_text(double v);

}  // namespace navbox::board
