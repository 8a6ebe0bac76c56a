// The fixture of the board reader's error tests (test_board_errors.cpp,
// test_board_file_syntax.cpp): a bad board file written to a temp project,
// its errors, and EXPECT_ERROR naming the line and the message.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "board_test_util.hpp"
#include "hal/board/board_file.hpp"

namespace navbox::board::test {

class BoardErrors : public ::testing::Test {
 protected:
  std::vector<BoardError> load(const BoardText& text, const std::string& name = "t") {
    return errors_of(load_board(project_.write_board(name, text.str())));
  }
  std::vector<BoardError> load_raw(const std::string& text) {
    return errors_of(load_board(project_.write_board("t", text)));
  }
  TempProject project_;
  BoardText t_;
};

#define EXPECT_ERROR(errors, line, text)                               \
  EXPECT_TRUE(has_error(errors, line, text))                           \
      << "expected at line " << (line) << ": " << (text) << "\ngot:\n" \
      << dump(errors)

}  // namespace navbox::board::test
