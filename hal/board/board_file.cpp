// Reading and TOML parsing of a board file (see board_file.hpp).
#include "hal/board/board_file.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "hal/board/toml_node.hpp"

namespace navbox::board {
namespace {

/// The file is absent: say what the folder holds instead, if it is a known mistake.
std::string missing_file_message(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::exists(file.parent_path() / "board.conf", ec)) {
    return "no such file, but the folder has a board.conf: board.conf is the old format; "
           "write the board as board.toml (TOML, see boards/README.md)";
  }
  return "no such file: a board folder holds a board.toml (see boards/README.md)";
}

/// toml++'s description, and what to do for the mistakes a board file is likely to have.
std::string syntax_message(const toml::parse_error& error) {
  std::string message(error.description());
  if (message.find("could not determine value type") != std::string::npos) {
    message +=
        "; a string needs quotes (\"mock\"), a number has no unit (units belong in the "
        "key name)";
  } else if (message.find("cannot redefine existing") != std::string::npos) {
    message += "; each key and each [section] may appear only once: keep one";
  }
  return message;
}

}  // namespace

std::optional<toml::table> parse_board_file(const std::filesystem::path& file, ErrorSink& errors) {
  return parse_toml_file(file, errors, missing_file_message(file), "a board file");
}

std::optional<toml::table> parse_toml_file(const std::filesystem::path& file, ErrorSink& errors,
                                           std::string_view missing_message,
                                           std::string_view what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    errors.add(0, std::filesystem::exists(file, ec) ? "is not a regular file"
                                                    : std::string(missing_message));
    return std::nullopt;
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxBoardFileBytes) {
    errors.add(0, ec ? "cannot read its size: " + ec.message()
                     : "is " + std::to_string(size) + " bytes, more than " + std::string(what) +
                           " can be (" + std::to_string(kMaxBoardFileBytes) +
                           "): is it the right file?");
    return std::nullopt;
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    errors.add(0, "cannot read the file (permissions?)");
    return std::nullopt;
  }
  try {
    return toml::parse(text.str(), file.string());
  } catch (const toml::parse_error& error) {
    errors.add(position_of(error.source()), syntax_message(error));
    return std::nullopt;
  }
}

}  // namespace navbox::board
