#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/plot/axis_ticks.hpp"
#include "sim/plot/bitmap_font.hpp"
#include "sim/plot/decimate.hpp"
#include "sim/plot/plot.hpp"
#include "sim/plot/png_writer.hpp"

namespace navbox::plot {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::uint32_t read_u32_be(const Bytes& data, std::size_t at) {
  return (std::uint32_t{data.at(at)} << 24) | (std::uint32_t{data.at(at + 1)} << 16) |
         (std::uint32_t{data.at(at + 2)} << 8) | std::uint32_t{data.at(at + 3)};
}

// Inflates a zlib stream made only of stored deflate blocks; checks header,
// block lengths and the Adler-32 trailer with gtest assertions.
Bytes inflate_stored(const Bytes& zlib) {
  Bytes out;
  EXPECT_GE(zlib.size(), 6U);
  EXPECT_EQ(zlib[0] & 0x0F, 8) << "compression method must be deflate";
  EXPECT_EQ((zlib[0] * 256 + zlib[1]) % 31, 0) << "zlib header check bits";
  std::size_t at = 2;
  bool final_block = false;
  while (!final_block) {
    if (at + 5 > zlib.size()) {
      ADD_FAILURE() << "truncated block header at " << at;
      return out;
    }
    final_block = (zlib[at] & 0x01) != 0;
    EXPECT_EQ((zlib[at] >> 1) & 0x03, 0) << "block type must be stored";
    const std::size_t length = zlib[at + 1] | (zlib[at + 2] << 8);
    const std::size_t complement = zlib[at + 3] | (zlib[at + 4] << 8);
    EXPECT_EQ(length ^ 0xFFFFU, complement) << "NLEN must be the complement of LEN";
    at += 5;
    if (at + length > zlib.size()) {
      ADD_FAILURE() << "block of " << length << " bytes runs past the stream";
      return out;
    }
    out.insert(out.end(), zlib.begin() + static_cast<std::ptrdiff_t>(at),
               zlib.begin() + static_cast<std::ptrdiff_t>(at + length));
    at += length;
  }
  EXPECT_EQ(at + 4, zlib.size()) << "Adler-32 must end the stream";
  EXPECT_EQ(read_u32_be(zlib, at), adler32(out));
  return out;
}

struct DecodedPng {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  Bytes scanlines;  // filter byte + RGB row, per row
  int idat_chunks = 0;
};

DecodedPng decode_png(const Bytes& png) {
  DecodedPng decoded;
  const Bytes signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  Bytes zlib;
  std::size_t at = signature.size();
  std::vector<std::string> chunk_types;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = read_u32_be(png, at);
    const std::string type(png.begin() + static_cast<std::ptrdiff_t>(at + 4),
                           png.begin() + static_cast<std::ptrdiff_t>(at + 8));
    chunk_types.push_back(type);
    const std::span<const std::uint8_t> typed(png.data() + at + 4, 4 + std::size_t{length});
    EXPECT_EQ(read_u32_be(png, at + 8 + length), crc32(typed)) << "bad CRC in " << type;
    const auto data_begin = png.begin() + static_cast<std::ptrdiff_t>(at + 8);
    if (type == "IHDR") {
      EXPECT_EQ(length, 13U);
      decoded.width = read_u32_be(png, at + 8);
      decoded.height = read_u32_be(png, at + 12);
      EXPECT_EQ(png[at + 16], 8) << "bit depth";
      EXPECT_EQ(png[at + 17], 2) << "colour type truecolour";
    } else if (type == "IDAT") {
      zlib.insert(zlib.end(), data_begin, data_begin + length);
      ++decoded.idat_chunks;
    }
    at += 12 + std::size_t{length};
  }
  EXPECT_EQ(at, png.size()) << "bytes after the last chunk";
  EXPECT_FALSE(chunk_types.empty());
  if (!chunk_types.empty()) {
    EXPECT_EQ(chunk_types.front(), "IHDR");
    EXPECT_EQ(chunk_types.back(), "IEND");
  }
  decoded.scanlines = inflate_stored(zlib);
  return decoded;
}

Bytes read_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

std::filesystem::path make_temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  auto dir = std::filesystem::temp_directory_path() /
             ("navbox_plot_" + std::string(info->name()) + "_" + std::to_string(stamp));
  std::filesystem::create_directories(dir);
  return dir;
}

Bytes as_bytes(std::string_view text) { return Bytes(text.begin(), text.end()); }

TEST(PngChecksums, MatchPublishedCheckValues) {
  EXPECT_EQ(crc32(as_bytes("123456789")), 0xCBF43926U);
  EXPECT_EQ(crc32({}), 0U);
  EXPECT_EQ(adler32(as_bytes("Wikipedia")), 0x11E60398U);
  EXPECT_EQ(adler32({}), 1U);
  const Bytes text = as_bytes("navbox plot checksums continue across calls");
  const std::span<const std::uint8_t> all(text);
  EXPECT_EQ(crc32(all.subspan(10), crc32(all.first(10))), crc32(all));
  EXPECT_EQ(adler32(all.subspan(7), adler32(all.first(7))), adler32(all));
}

TEST(PngZlibStored, RoundTripsAcrossBlockBoundaries) {
  for (const std::size_t size : {0UL, 1UL, 65535UL, 65536UL, 200001UL}) {
    Bytes data(size);
    for (std::size_t i = 0; i < size; ++i) data[i] = static_cast<std::uint8_t>(i * 7 + i / 251);
    EXPECT_EQ(inflate_stored(zlib_stored(data)), data) << "size " << size;
  }
}

TEST(PngEncoder, SmallImageDecodesToItsPixels) {
  RgbImage image(3, 2, {10, 20, 30});
  image.set_pixel(2, 1, {200, 100, 50});
  image.set_pixel(5, 5, {1, 2, 3});  // outside: ignored
  const DecodedPng decoded = decode_png(encode_png(image));
  EXPECT_EQ(decoded.width, 3U);
  EXPECT_EQ(decoded.height, 2U);
  const Bytes expected = {0, 10, 20, 30, 10, 20, 30, 10,  20,  30,
                          0, 10, 20, 30, 10, 20, 30, 200, 100, 50};
  EXPECT_EQ(decoded.scanlines, expected);
  EXPECT_THROW(image.pixel(3, 0), std::out_of_range);
}

TEST(Figure, WritesLargeMultiPanelPng) {
  constexpr int kWidth = 1200;
  constexpr int kHeight = 1600;
  constexpr std::size_t kPoints = 300000;
  std::vector<double> t(kPoints);
  std::vector<double> wave(kPoints);
  std::vector<double> noisy(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) {
    t[i] = static_cast<double>(i) * 1e-3;
    wave[i] = std::sin(2.0 * std::numbers::pi * 0.1 * t[i]);
    noisy[i] = wave[i] + 0.2 * std::sin(static_cast<double>(i) * 1.7);
  }
  noisy[1000] = std::numeric_limits<double>::quiet_NaN();

  Figure figure(kWidth, kHeight, 6);
  figure.title("navbox_plot test figure");
  for (std::size_t p = 0; p < figure.panel_count(); ++p) {
    figure.panel(p).title("panel " + std::to_string(p)).x_label("t [s]").y_label("value [m]");
  }
  figure.panel(0).line(t, noisy, {.label = "noisy"}).line(t, wave, {.label = "truth"});
  figure.panel(1).line(t, wave, {.label = "dashed", .style = LineStyle::kDashed});
  figure.panel(2).scatter(std::span(t).first(200), std::span(wave).first(200),
                          {.label = "markers", .shape = MarkerShape::kSquare});
  figure.panel(3).line(t, wave).y_limits(-0.5, 0.5).x_limits(10.0, 20.0);
  figure.panel(4).line(t, wave, {.color = colors::kRed}).legend(LegendPlacement::kHidden);

  const std::filesystem::path dir = make_temp_dir();
  const std::filesystem::path path = dir / "figure.png";
  figure.save_png(path);
  const DecodedPng decoded = decode_png(read_file(path));
  std::filesystem::remove_all(dir);

  ASSERT_EQ(decoded.width, static_cast<std::uint32_t>(kWidth));
  ASSERT_EQ(decoded.height, static_cast<std::uint32_t>(kHeight));
  EXPECT_GT(decoded.idat_chunks, 1);
  const std::size_t row_bytes = 1 + 3 * std::size_t{kWidth};
  ASSERT_EQ(decoded.scanlines.size(), row_bytes * kHeight);

  std::size_t ink_pixels = 0;
  std::size_t red_pixels = 0;
  for (std::size_t row = 0; row < kHeight; ++row) {
    const std::uint8_t* line = decoded.scanlines.data() + row * row_bytes;
    ASSERT_EQ(line[0], 0) << "filter type of row " << row;
    for (std::size_t x = 0; x < kWidth; ++x) {
      const Rgb pixel{line[1 + 3 * x], line[2 + 3 * x], line[3 + 3 * x]};
      if (pixel != colors::kWhite) ++ink_pixels;
      if (pixel == colors::kRed) ++red_pixels;
    }
  }
  EXPECT_GT(ink_pixels, std::size_t{kWidth} * kHeight / 50);
  EXPECT_GT(red_pixels, 1000U) << "the red series of panel 4 must be drawn";
}

TEST(Figure, RendersSeriesColourInsidePlotArea) {
  Figure figure(400, 300);
  const std::vector<double> x = {0.0, 1.0};
  const std::vector<double> y = {0.5, 0.5};
  figure.panel(0).line(x, y, {.color = colors::kGreen, .width_px = 3}).y_limits(0.0, 1.0);
  const RgbImage image = figure.render();
  int green_rows = 0;
  for (int row = 0; row < image.height(); ++row) {
    if (image.pixel(image.width() / 2, row) == colors::kGreen) ++green_rows;
  }
  EXPECT_EQ(green_rows, 3) << "a 3 px horizontal line crosses the middle column";
}

TEST(Figure, SavePngReportsUnwritablePath) {
  Figure figure(200, 100);
  const std::filesystem::path path = "/nonexistent_navbox_dir/figure.png";
  try {
    figure.save_png(path);
    FAIL() << "save_png must throw";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

TEST(Figure, RejectsBadArguments) {
  EXPECT_THROW(Figure(0, 100), std::invalid_argument);
  EXPECT_THROW(Figure(100, 100, 0), std::invalid_argument);
  Figure figure(100, 100, 2);
  EXPECT_THROW(figure.panel(2), std::out_of_range);
  const std::vector<double> two = {1.0, 2.0};
  const std::vector<double> three = {1.0, 2.0, 3.0};
  EXPECT_THROW(figure.panel(0).line(two, three), std::invalid_argument);
  EXPECT_THROW(figure.panel(0).y_limits(1.0, 1.0), std::invalid_argument);
}

TEST(AxisTicks, UsesNiceStepsAndLabels) {
  EXPECT_DOUBLE_EQ(nice_tick_step(10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(nice_tick_step(0.9, 4), 0.5);
  EXPECT_DOUBLE_EQ(nice_tick_step(1000.0, 10), 100.0);
  const AxisTicks ticks = make_ticks({-0.33, 0.61}, 5);
  EXPECT_DOUBLE_EQ(ticks.step, 0.2);
  const std::vector<std::string> expected = {"-0.2", "0.0", "0.2", "0.4", "0.6"};
  EXPECT_EQ(ticks.labels, expected);
  EXPECT_EQ(format_tick(-1e-17, 0.1), "0.0");
  EXPECT_EQ(format_tick(3.0, 1.0), "3");
  EXPECT_EQ(format_tick(2.5e6, 5e5), "2.5e+06");
  const AxisLimits flat = autoscale_limits(2.0, 2.0, 0.05);
  EXPECT_LT(flat.lo, 2.0);
  EXPECT_GT(flat.hi, 2.0);
}

TEST(Decimate, KeepsColumnExtremesAndBreaks) {
  std::vector<PixelPoint> points;
  for (int i = 0; i < 100000; ++i) {
    const double x = i * 1e-3;  // 100 columns
    points.push_back({x, std::sin(i * 0.01) * 50.0});
  }
  points[50000].y = std::numeric_limits<double>::quiet_NaN();
  const std::vector<PixelPoint> out = decimate_min_max(points);
  EXPECT_LE(out.size(), 4U * 102U + 1U);
  double lowest = 1e9;
  double highest = -1e9;
  int breaks = 0;
  for (const auto& point : out) {
    if (std::isnan(point.y)) {
      ++breaks;
      continue;
    }
    lowest = std::min(lowest, point.y);
    highest = std::max(highest, point.y);
  }
  EXPECT_EQ(breaks, 1);
  EXPECT_NEAR(lowest, -50.0, 1e-3);
  EXPECT_NEAR(highest, 50.0, 1e-3);
}

TEST(BitmapFont, EveryVisibleGlyphHasInk) {
  for (char c = '!'; c <= '~'; ++c) {
    bool ink = false;
    for (int row = 0; row < kGlyphHeightPx; ++row) {
      for (int column = 0; column < kGlyphWidthPx; ++column) ink |= glyph_pixel(c, column, row);
    }
    EXPECT_TRUE(ink) << "glyph '" << c << "'";
  }
  EXPECT_FALSE(glyph_pixel('A', kGlyphWidthPx, 0));
  EXPECT_EQ(text_width_px("abc", 2), (3 * kGlyphAdvancePx - 1) * 2);
}

}  // namespace
}  // namespace navbox::plot
