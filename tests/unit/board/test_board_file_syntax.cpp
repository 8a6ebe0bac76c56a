// The board reader on files that are wrong as files: TOML syntax errors with
// their line and column, keys and values where sections belong, arrays of the
// wrong shape, Windows line endings, the old INI-like board.conf, missing and
// oversized files, and randomly mutated files that must never crash it.
#include <random>

#include "board_errors_fixture.hpp"

namespace navbox::board::test {
namespace {

TEST_F(BoardErrors, TomlSyntaxErrorNamesLineAndColumn) {
  BoardText words;
  const int no_eq = words.add("imu", "just some words");
  auto e = load(words);
  ASSERT_EQ(e.size(), 1u) << "TOML reading stops at a syntax error:\n" << dump(e);
  EXPECT_TRUE(has_error_at(e, no_eq, 6, "expected '=', saw 's'")) << dump(e);
  EXPECT_TRUE(format(e[0]).ends_with("/boards/t/board.toml:" + std::to_string(no_eq) +
                                     ":6: Error while parsing key-value pair: expected '=', saw "
                                     "'s'"))
      << dump(e);

  BoardText header;
  const int bad_header = header.add("can", "[broken");
  e = load(header);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_TRUE(has_error_at(e, bad_header, 8, "parsing table header: expected ']'")) << dump(e);

  BoardText no_value;
  const int empty = no_value.add("dds", "domain_idx =");
  e = load(no_value);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_ERROR(e, empty, "expected value");

  BoardText unquoted;
  const int any = unquoted.set("thread.link", "cpu", "any");
  e = load(unquoted);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_TRUE(has_error_at(e, any, 7, "could not determine value type; a string needs quotes"))
      << dump(e);

  BoardText open_array;
  const int array = open_array.set("trigger", "gpio_lines", "[0, 1");
  e = load(open_array);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_GE(e[0].line, array);
  EXPECT_GT(e[0].column, 0);
  EXPECT_NE(e[0].message.find("parsing array"), std::string::npos) << dump(e);
}

TEST_F(BoardErrors, KeyOutsideASectionAndValuesWhereSectionsBelong) {
  auto e = load_raw("name = \"x\"\n" + BoardText().str());
  EXPECT_TRUE(has_error_at(e, 1, 1, "key 'name' outside any section: start with [board]"))
      << dump(e);
  BoardText t;
  t.remove_section("camera");
  e = load_raw("camera = 5\n" + t.str());
  EXPECT_TRUE(has_error_at(e, 1, 1, "'camera' is a section: write [camera] and its keys"))
      << dump(e);
}

TEST_F(BoardErrors, UnknownDaemonAndSubTable) {
  t_.append("[daemon.stereoo]");
  const int daemon = t_.line_count();
  t_.append("cpu = 0");
  t_.append("[imu.extra]");
  const int extra = t_.line_count();
  t_.append("x = 1");
  const auto e = load(t_);
  EXPECT_ERROR(e, daemon, "unknown section [daemon.stereoo] (did you mean 'daemon.stereo'?)");
  EXPECT_ERROR(e, extra, "unknown key 'extra' in [imu]");
}

TEST_F(BoardErrors, ArraysOfTheWrongLengthOrElementType) {
  const int lines = t_.set("trigger", "gpio_lines", "[]");
  auto e = load(t_);
  EXPECT_ERROR(e, lines, "'gpio_lines' in [trigger] must list 1 to 4 lines (one per camera trigger), got 0");
  t_.set("trigger", "gpio_lines", "[0, 1, 2, 3, 4]");
  EXPECT_ERROR(load(t_), lines, "must list 1 to 4 lines (one per camera trigger), got 5");
  t_.set("trigger", "gpio_lines", R"(["0"])");
  EXPECT_ERROR(load(t_), lines,
               "'gpio_lines = [\"0\"]' in [trigger]: expected an array of integers 0..1023 ([] for "
               "none), got a string as element 1");
  t_.set("trigger", "gpio_lines", "[0, 2000]");
  EXPECT_ERROR(load(t_), lines, "got 2000 (out of range) as element 2");
  t_.set("trigger", "gpio_lines", "[0, 0]");
  EXPECT_ERROR(load(t_), lines, "'gpio_lines' in [trigger] lists 0 twice");
  t_.set("trigger", "gpio_lines", "0");
  EXPECT_ERROR(load(t_), lines,
               "'gpio_lines = 0' in [trigger]: expected an array of integers 0..1023 ([] for "
               "none), got an integer");
  t_.set("trigger", "gpio_lines", "[0]");
  const int peers = t_.set("dds", "peers", quoted("127.0.0.1"));
  EXPECT_ERROR(load(t_), peers,
               "'peers = \"127.0.0.1\"' in [dds]: expected an array of names without spaces ([] "
               "for none), got a string");
  t_.set("dds", "peers", R"(["127.0.0.1", 5])");
  EXPECT_ERROR(load(t_), peers, "got an integer as element 2");
}

TEST_F(BoardErrors, WindowsLineEndingsAreTomlToo) {
  std::string crlf;
  for (const char c : BoardText().str()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto result = load_board(project_.write_board("t", crlf));
  EXPECT_TRUE(std::holds_alternative<BoardConfig>(result)) << dump(errors_of(result));
}

TEST_F(BoardErrors, FolderWithOnlyTheIniLikeBoardConf) {
  const auto dir = project_.write_board_as("old", "board.conf", "[board]\nname = old\n");
  const auto e = errors_of(load_board(dir));
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_EQ(e[0].line, 0);
  EXPECT_TRUE(e[0].file.ends_with("/boards/old/board.toml")) << e[0].file;
  EXPECT_NE(e[0].message.find("the folder has a board.conf: board.conf is the old format; write "
                              "the board as board.toml"),
            std::string::npos)
      << dump(e);
}

TEST_F(BoardErrors, MissingFileAndOversizedFile) {
  auto e = errors_of(load_board(project_.root() / "boards" / "absent"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].line, 0);
  EXPECT_NE(e[0].message.find("no such file: a board folder holds a board.toml"),
            std::string::npos)
      << dump(e);
  e = load_raw(std::string(kMaxBoardFileBytes + 1, '#'));
  EXPECT_ERROR(e, 0, "more than a board file can be");
}

TEST_F(BoardErrors, MutatedFilesNeverCrashTheReader) {
  // Deterministic fuzzing: byte flips, line drops and duplications of the base board.
  std::mt19937 rng(20240613u);
  const std::string base = BoardText().str();
  int rejected = 0;
  for (int i = 0; i < 100; ++i) {
    std::string text = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = static_cast<char>(rng() % 256);
          break;
        case 1:
          text.erase(at, rng() % 40);
          break;
        case 2:
          text.insert(at, text.substr(rng() % text.size(), rng() % 40));
          break;
        default:
          text[at] = "=[]#,.\n 9-"[rng() % 11];
          break;
      }
    }
    const auto result = load_board(project_.write_board("t", text));
    if (const auto* errors = std::get_if<std::vector<BoardError>>(&result)) {
      ++rejected;
      for (const auto& error : *errors) {
        EXPECT_FALSE(error.message.empty());
        EXPECT_GE(error.line, 0);
      }
    }
  }
  EXPECT_GT(rejected, 60) << "most mutations must be caught";
}

}  // namespace
}  // namespace navbox::board::test
