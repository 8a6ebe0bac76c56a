#include "png_writer.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace navbox::plot {

namespace {

constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) {
      c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    }
    table[n] = c;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

// Largest LEN of one stored deflate block.
constexpr std::size_t kMaxStoredBlock = 65535;
// Size of one IDAT chunk's data; the zlib stream is split across chunks.
constexpr std::size_t kIdatChunkBytes = 1U << 20;

void append_u32_be(std::vector<std::uint8_t>& out, std::uint32_t value) {
  out.push_back(static_cast<std::uint8_t>(value >> 24));
  out.push_back(static_cast<std::uint8_t>(value >> 16));
  out.push_back(static_cast<std::uint8_t>(value >> 8));
  out.push_back(static_cast<std::uint8_t>(value));
}

void append_u16_le(std::vector<std::uint8_t>& out, std::uint16_t value) {
  out.push_back(static_cast<std::uint8_t>(value & 0xFFU));
  out.push_back(static_cast<std::uint8_t>(value >> 8));
}

void append_chunk(std::vector<std::uint8_t>& out, const char (&type)[5],
                  std::span<const std::uint8_t> data) {
  append_u32_be(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(type[i]));
  out.insert(out.end(), data.begin(), data.end());
  const std::span<const std::uint8_t> crc_input(out.data() + type_at, 4 + data.size());
  append_u32_be(out, crc32(crc_input));
}

}  // namespace

RgbImage::RgbImage(int width_px, int height_px, Rgb background)
    : width_px_(width_px), height_px_(height_px) {
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("RgbImage: width and height must be positive, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  bytes_.resize(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3);
  fill(background);
}

std::size_t RgbImage::offset(int x, int y) const {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_px_) +
          static_cast<std::size_t>(x)) *
         3;
}

void RgbImage::set_pixel(int x, int y, Rgb color) {
  if (!contains(x, y)) return;
  const std::size_t at = offset(x, y);
  bytes_[at] = color.r;
  bytes_[at + 1] = color.g;
  bytes_[at + 2] = color.b;
}

Rgb RgbImage::pixel(int x, int y) const {
  if (!contains(x, y)) {
    throw std::out_of_range("RgbImage::pixel(" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(width_px_) + "x" +
                            std::to_string(height_px_));
  }
  const std::size_t at = offset(x, y);
  return {bytes_[at], bytes_[at + 1], bytes_[at + 2]};
}

void RgbImage::fill(Rgb color) {
  for (std::size_t at = 0; at < bytes_.size(); at += 3) {
    bytes_[at] = color.r;
    bytes_[at + 1] = color.g;
    bytes_[at + 2] = color.b;
  }
}

std::uint32_t crc32(std::span<const std::uint8_t> data, std::uint32_t crc) {
  std::uint32_t c = crc ^ 0xFFFFFFFFU;
  for (const std::uint8_t byte : data) {
    c = kCrcTable[(c ^ byte) & 0xFFU] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFU;
}

std::uint32_t adler32(std::span<const std::uint8_t> data, std::uint32_t adler) {
  constexpr std::uint32_t kModulus = 65521;
  // 5552 is the largest run for which the sums cannot overflow 32 bits.
  constexpr std::size_t kRun = 5552;
  std::uint32_t a = adler & 0xFFFFU;
  std::uint32_t b = adler >> 16;
  std::size_t at = 0;
  while (at < data.size()) {
    const std::size_t end = std::min(data.size(), at + kRun);
    for (; at < end; ++at) {
      a += data[at];
      b += a;
    }
    a %= kModulus;
    b %= kModulus;
  }
  return (b << 16) | a;
}

std::vector<std::uint8_t> zlib_stored(std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out;
  const std::size_t block_count =
      std::max<std::size_t>(1, (data.size() + kMaxStoredBlock - 1) / kMaxStoredBlock);
  out.reserve(2 + data.size() + block_count * 5 + 4);
  // CMF: deflate, 32 KiB window. FLG: no dictionary, fastest; (CMF*256+FLG) % 31 == 0.
  out.push_back(0x78);
  out.push_back(0x01);
  for (std::size_t block = 0; block < block_count; ++block) {
    const std::size_t begin = block * kMaxStoredBlock;
    const std::size_t length = std::min(kMaxStoredBlock, data.size() - begin);
    const bool final_block = block + 1 == block_count;
    out.push_back(final_block ? 0x01 : 0x00);  // BFINAL bit, BTYPE = 00 (stored)
    const auto len = static_cast<std::uint16_t>(length);
    append_u16_le(out, len);
    append_u16_le(out, static_cast<std::uint16_t>(~len));
    out.insert(out.end(), data.begin() + static_cast<std::ptrdiff_t>(begin),
               data.begin() + static_cast<std::ptrdiff_t>(begin + length));
  }
  append_u32_be(out, adler32(data));
  return out;
}

std::vector<std::uint8_t> encode_png(const RgbImage& image) {
  const auto width = static_cast<std::size_t>(image.width());
  const auto height = static_cast<std::size_t>(image.height());
  const std::size_t row_bytes = width * 3;

  std::vector<std::uint8_t> scanlines;
  scanlines.reserve(height * (1 + row_bytes));
  const std::span<const std::uint8_t> pixels = image.bytes();
  for (std::size_t y = 0; y < height; ++y) {
    scanlines.push_back(0);  // filter type 0: None
    const auto row = pixels.subspan(y * row_bytes, row_bytes);
    scanlines.insert(scanlines.end(), row.begin(), row.end());
  }
  const std::vector<std::uint8_t> zlib = zlib_stored(scanlines);

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  png.reserve(zlib.size() + 128 + (zlib.size() / kIdatChunkBytes + 1) * 12);

  std::vector<std::uint8_t> header;
  append_u32_be(header, static_cast<std::uint32_t>(width));
  append_u32_be(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bit, truecolour, deflate, adaptive, none
  append_chunk(png, "IHDR", header);

  const std::span<const std::uint8_t> stream(zlib);
  for (std::size_t at = 0; at < stream.size(); at += kIdatChunkBytes) {
    append_chunk(png, "IDAT", stream.subspan(at, std::min(kIdatChunkBytes, stream.size() - at)));
  }
  append_chunk(png, "IEND", {});
  return png;
}

void write_png_file(const std::filesystem::path& path, const RgbImage& image) {
  const std::vector<std::uint8_t> png = encode_png(image);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) {
    throw std::runtime_error("write_png_file: cannot open '" + path.string() +
                             "' for writing: " + std::strerror(errno));
  }
  file.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  file.close();
  if (!file) {
    throw std::runtime_error("write_png_file: writing " + std::to_string(png.size()) +
                             " bytes to '" + path.string() + "' failed: " + std::strerror(errno));
  }
}

}  // namespace navbox::plot
