// Reads and validates a board folder: <dir>/board.toml (format: boards/README.md).
// Start-up code: it allocates and reads files, and runs before any RT thread.
#pragma once

#include <filesystem>
#include <variant>
#include <vector>

#include "hal/board/board_config.hpp"
#include "hal/board/board_error.hpp"

namespace navbox::board {

/// Loads <dir>/board.toml; returns the config, or every error found (not just
/// the first; a TOML syntax error stops the reading). Checks TOML syntax, known
/// sections and keys, types and units, and
/// the board's own consistency (board_rules.hpp). Toolchain paths are
/// relative to the project root, the folder that holds boards/ (dir/../..).
[[nodiscard]] std::variant<BoardConfig, std::vector<BoardError>> load_board(
    const std::filesystem::path& dir);

}  // namespace navbox::board
