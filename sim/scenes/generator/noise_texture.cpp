#include "sim/scenes/generator/noise_texture.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

namespace navbox::sim {

namespace {

double smooth(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

/// One octave: a periodic lattice of cells × cells uniform values, interpolated with a quintic fade.
void add_value_noise(cv::Mat& acc, int period_px, double amplitude, std::mt19937_64& rng) {
  const int n = acc.rows, cells = n / period_px;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> lattice(static_cast<std::size_t>(cells * cells));
  for (double& v : lattice) v = uniform(rng);
  const auto at = [&](int i, int j) {
    return lattice[static_cast<std::size_t>(((j % cells) * cells) + (i % cells))];
  };
  for (int y = 0; y < n; ++y) {
    const double fy = static_cast<double>(y) / period_px;
    const int j = static_cast<int>(fy);
    const double ty = smooth(fy - j);
    auto* row = acc.ptr<double>(y);
    for (int x = 0; x < n; ++x) {
      const double fx = static_cast<double>(x) / period_px;
      const int i = static_cast<int>(fx);
      const double tx = smooth(fx - i);
      const double top = at(i, j) + tx * (at(i + 1, j) - at(i, j));
      const double bottom = at(i, j + 1) + tx * (at(i + 1, j + 1) - at(i, j + 1));
      row[x] += amplitude * (top + ty * (bottom - top));
    }
  }
}

/// Soft discs, wrapped around the tile's edges.
void add_blobs(cv::Mat& acc, int count, double radius_px, double amplitude, std::mt19937_64& rng) {
  const int n = acc.rows;
  std::uniform_real_distribution<double> where(0.0, n), size(0.4, 1.6), sign(-1.0, 1.0);
  for (int b = 0; b < count; ++b) {
    const double cx = where(rng), cy = where(rng), r = radius_px * size(rng), a = amplitude * sign(rng);
    const int extent = static_cast<int>(std::ceil(2.5 * r));
    for (int dy = -extent; dy <= extent; ++dy) {
      for (int dx = -extent; dx <= extent; ++dx) {
        const int x = ((static_cast<int>(cx) + dx) % n + n) % n, y = ((static_cast<int>(cy) + dy) % n + n) % n;
        const double d2 = (dx * dx + dy * dy) / (r * r);
        acc.at<double>(y, x) += a * std::exp(-2.0 * d2 * d2);  // flat top, soft edge
      }
    }
  }
}

}  // namespace

cv::Mat make_noise_texture(const NoiseTextureRecipe& recipe) {
  if (recipe.size_px % recipe.base_period_px != 0 || (recipe.base_period_px >> (recipe.octaves - 1)) < 2) {
    throw std::invalid_argument("noise texture: size must be a multiple of the base period, and the finest period >= 2 px");
  }
  std::mt19937_64 rng(recipe.seed);
  cv::Mat acc(recipe.size_px, recipe.size_px, CV_64FC1, cv::Scalar(0.0));
  double amplitude = 1.0;
  for (int k = 0; k < recipe.octaves; ++k) {
    add_value_noise(acc, recipe.base_period_px >> k, amplitude, rng);
    amplitude *= recipe.persistence;
  }
  if (recipe.blobs > 0) add_blobs(acc, recipe.blobs, recipe.blob_radius_px, 1.2, rng);
  cv::Scalar mean, stddev;
  cv::meanStdDev(acc, mean, stddev);
  cv::Mat out;
  acc.convertTo(out, CV_8UC1, recipe.contrast_dn / stddev[0], recipe.mean_dn - mean[0] * recipe.contrast_dn / stddev[0]);
  return out;
}

}  // namespace navbox::sim
