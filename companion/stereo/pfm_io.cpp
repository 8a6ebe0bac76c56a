#include "companion/stereo/pfm_io.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace navbox::stereo {
namespace {
constexpr bool kLittleEndian = std::endian::native == std::endian::little;

float byte_swapped(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  u = __builtin_bswap32(u);
  std::memcpy(&v, &u, sizeof v);
  return v;
}
}  // namespace

std::string write_pfm(const std::string& path, const FloatImage& image) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return "cannot open " + path + " for writing";
  out << "Pf\n" << image.width_px << ' ' << image.height_px << '\n' << (kLittleEndian ? "-1.0" : "1.0") << '\n';
  for (int y = image.height_px - 1; y >= 0; --y) {
    out.write(reinterpret_cast<const char*>(image.pixels.data() + static_cast<std::size_t>(y) * image.width_px),
              static_cast<std::streamsize>(image.width_px * sizeof(float)));
  }
  if (!out) return "cannot write " + path;
  return {};
}

std::string read_pfm(const std::string& path, FloatImage& image) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open " + path;
  std::string magic;
  int w = 0;
  int h = 0;
  double scale = 0.0;
  in >> magic >> w >> h >> scale;
  if (magic != "Pf" || w <= 0 || h <= 0 || scale == 0.0) return path + " is not a one-channel PFM (Pf)";
  in.get();  // the single whitespace after the scale
  image.width_px = w;
  image.height_px = h;
  image.pixels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0f);
  const bool swap = (scale < 0.0) != kLittleEndian;
  for (int y = h - 1; y >= 0; --y) {
    float* row = image.pixels.data() + static_cast<std::size_t>(y) * w;
    in.read(reinterpret_cast<char*>(row), static_cast<std::streamsize>(w * sizeof(float)));
    if (swap) {
      for (int x = 0; x < w; ++x) row[x] = byte_swapped(row[x]);
    }
  }
  if (!in) return path + " ends before its " + std::to_string(w) + "x" + std::to_string(h) + " pixels";
  return {};
}

}  // namespace navbox::stereo
