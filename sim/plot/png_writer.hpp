// RGB raster image and a dependency-free PNG encoder.
//
// The encoder writes 8-bit truecolour PNGs whose zlib stream uses *stored*
// (uncompressed) deflate blocks, so it needs no zlib: CRC-32 and Adler-32 are
// implemented here. Files are large (3 bytes per pixel) but exact and fast.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace navbox::plot {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// Row-major 8-bit RGB image; (0, 0) is the top-left pixel.
class RgbImage {
 public:
  RgbImage(int width_px, int height_px, Rgb background = {255, 255, 255});

  int width() const { return width_px_; }
  int height() const { return height_px_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_px_ && y < height_px_; }

  // Writes outside the image are ignored, so callers may draw partly outside.
  void set_pixel(int x, int y, Rgb color);
  // Throws std::out_of_range outside the image.
  Rgb pixel(int x, int y) const;
  void fill(Rgb color);

  // width() * height() * 3 bytes, rows top to bottom, R G B per pixel.
  std::span<const std::uint8_t> bytes() const { return bytes_; }

 private:
  std::size_t offset(int x, int y) const;

  int width_px_;
  int height_px_;
  std::vector<std::uint8_t> bytes_;
};

// CRC-32 (ISO 3309 / PNG). Pass a previous result as `crc` to continue it.
std::uint32_t crc32(std::span<const std::uint8_t> data, std::uint32_t crc = 0);

// Adler-32 (RFC 1950). Pass a previous result as `adler` to continue it.
std::uint32_t adler32(std::span<const std::uint8_t> data, std::uint32_t adler = 1);

// zlib stream (RFC 1950) of `data` made of stored deflate blocks (RFC 1951).
std::vector<std::uint8_t> zlib_stored(std::span<const std::uint8_t> data);

// The complete PNG file: signature, IHDR, IDAT chunk(s), IEND.
std::vector<std::uint8_t> encode_png(const RgbImage& image);

// Writes encode_png(image) to `path`; throws std::runtime_error naming the path
// and the reason when the file cannot be opened or written.
void write_png_file(const std::filesystem::path& path, const RgbImage& image);

}  // namespace navbox::plot
