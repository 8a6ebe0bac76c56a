// Formatting of board-file errors (see board_error.hpp).
#include "hal/board/board_error.hpp"

namespace navbox::board {

std::string format(const BoardError& error) {
  if (error.line <= 0) return error.file + ": " + error.message;
  std::string where = error.file + ":" + std::to_string(error.line);
  if (error.column > 0) where += ":" + std::to_string(error.column);
  return where + ": " + error.message;
}

}  // namespace navbox::board
