// Where something is in a board file: 1-based line and column. Line 0 means
// the file as a whole; column 0 means the whole line.
#pragma once

namespace navbox::board {

struct SourcePosition {
  int line = 0;
  int column = 0;
};

}  // namespace navbox::board
