// A problem found in a board file: where it is (file, line and, where known,
// column) and what is wrong, in words that say how to fix it. Line 0 means
// the file as a whole (a missing table, a file that cannot be read).
#pragma once

#include <string>
#include <vector>

#include "hal/board/source_position.hpp"

namespace navbox::board {

struct BoardError {
  std::string file;
  int line = 0;
  int column = 0;  ///< 0: not known, the line as a whole
  std::string message;
};

/// "boards/x/board.toml:12:7: message", "boards/x/board.toml:12: message" for
/// column 0, or "boards/x/board.toml: message" for line 0.
[[nodiscard]] std::string format(const BoardError& error);

/// Collects the errors of one file, so that every problem is reported, not just the first.
class ErrorSink {
 public:
  explicit ErrorSink(std::string file) : file_(std::move(file)) {}
  void add(SourcePosition at, std::string message) {
    errors_.push_back({file_, at.line, at.column, std::move(message)});
  }
  void add(int line, std::string message) { add(SourcePosition{line, 0}, std::move(message)); }
  [[nodiscard]] bool empty() const { return errors_.empty(); }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::vector<BoardError> take() { return std::move(errors_); }

 private:
  std::string file_;
  std::vector<BoardError> errors_;
};

}  // namespace navbox::board
