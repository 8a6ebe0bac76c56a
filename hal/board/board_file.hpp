// The file of a board folder, <dir>/board.toml, read and parsed as TOML
// (toml++), without its meaning. A file that is missing, too large or not
// valid TOML is reported here, a TOML error as file:line:column with the
// parser's description; what the tables and keys mean is the board reader's
// business (board_reader.cpp).
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string_view>

#include "hal/board/board_error.hpp"

namespace navbox::board {

/// Name of the file in a board folder.
inline constexpr std::string_view kBoardFileName = "board.toml";

/// Largest board file accepted: a board file is a page of text.
inline constexpr std::size_t kMaxBoardFileBytes = 256 * 1024;

/// Reads and parses a TOML file of the board-file family (a board, a vehicle)
/// with the same checks and messages: missing_message when it does not exist,
/// what ("a vehicle file") in the size message; nullopt on any error.
[[nodiscard]] std::optional<toml::table> parse_toml_file(const std::filesystem::path& file,
                                                         ErrorSink& errors,
                                                         std::string_view missing_message,
                                                         std::string_view what);

/// Reads and parses file (errors go to errors, whose file it is); nullopt on any error.
[[nodiscard]] std::optional<toml::table> parse_board_file(const std::filesystem::path& file,
                                                          ErrorSink& errors);

}  // namespace navbox::board
