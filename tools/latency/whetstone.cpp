// Whetstone modules 1-11 (see whetstone.hpp). Kept close to the C version,
// with 1-based arrays as in the original so the integer module's indices stay
// the published ones.
#include "whetstone.hpp"

#include <cmath>

namespace navbox::latency {
namespace {

constexpr double kT = 0.499975;
constexpr double kT1 = 0.50025;
constexpr double kT2 = 2.0;

struct State {
  double e1[5] = {0, 0, 0, 0, 0};
  int j = 0, k = 0, l = 0;
};

void pa(double* e) {
  for (int j = 0; j < 6; ++j) {
    e[1] = (e[1] + e[2] + e[3] - e[4]) * kT;
    e[2] = (e[1] + e[2] - e[3] + e[4]) * kT;
    e[3] = (e[1] - e[2] + e[3] + e[4]) * kT;
    e[4] = (-e[1] + e[2] + e[3] + e[4]) / kT2;
  }
}

void p3(double x, double y, double* z) {
  double x1 = x;
  double y1 = y;
  x1 = kT * (x1 + y1);
  y1 = kT * (x1 + y1);
  *z = (x1 + y1) / kT2;
}

void p0(State& s) {
  s.e1[s.j] = s.e1[s.k];
  s.e1[s.k] = s.e1[s.l];
  s.e1[s.l] = s.e1[s.j];
}

}  // namespace

WhetstoneResult run_whetstone(std::int64_t loops) {
  const std::int64_t n1 = 0, n2 = 12 * loops, n3 = 14 * loops, n4 = 345 * loops, n6 = 210 * loops,
                     n7 = 32 * loops, n8 = 899 * loops, n9 = 616 * loops, n10 = 0, n11 = 93 * loops;
  State s;
  WhetstoneResult r;
  // Module 1: simple identifiers
  double x1 = 1.0, x2 = -1.0, x3 = -1.0, x4 = -1.0;
  for (std::int64_t i = 0; i < n1; ++i) {
    x1 = (x1 + x2 + x3 - x4) * kT;
    x2 = (x1 + x2 - x3 + x4) * kT;
    x3 = (x1 - x2 + x3 + x4) * kT;
    x4 = (-x1 + x2 + x3 + x4) * kT;
  }
  r.checksum += x1 + x2 + x3 + x4;
  // Module 2: array elements
  double* e1 = s.e1;
  e1[1] = 1.0;
  e1[2] = -1.0;
  e1[3] = -1.0;
  e1[4] = -1.0;
  for (std::int64_t i = 0; i < n2; ++i) {
    e1[1] = (e1[1] + e1[2] + e1[3] - e1[4]) * kT;
    e1[2] = (e1[1] + e1[2] - e1[3] + e1[4]) * kT;
    e1[3] = (e1[1] - e1[2] + e1[3] + e1[4]) * kT;
    e1[4] = (-e1[1] + e1[2] + e1[3] + e1[4]) * kT;
  }
  // Module 3: array as parameter
  for (std::int64_t i = 0; i < n3; ++i) pa(e1);
  r.checksum += e1[1] + e1[2] + e1[3] + e1[4];
  // Module 4: conditional jumps
  int j = 1;
  for (std::int64_t i = 0; i < n4; ++i) {
    j = (j == 1) ? 2 : 3;
    j = (j > 2) ? 0 : 1;
    j = (j < 1) ? 1 : 0;
  }
  // Module 6: integer arithmetic
  j = 1;
  int k = 2, l = 3;
  for (std::int64_t i = 0; i < n6; ++i) {
    j = j * (k - j) * (l - k);
    k = l * k - (l - j) * k;
    l = (l - k) * (k + j);
    e1[l - 1] = j + k + l;
    e1[k - 1] = j * k * l;
  }
  r.checksum += e1[1] + e1[2] + double(j + k + l);
  // Module 7: trigonometric functions
  double x = 0.5, y = 0.5;
  for (std::int64_t i = 0; i < n7; ++i) {
    x = kT * std::atan(kT2 * std::sin(x) * std::cos(x) / (std::cos(x + y) + std::cos(x - y) - 1.0));
    y = kT * std::atan(kT2 * std::sin(y) * std::cos(y) / (std::cos(x + y) + std::cos(x - y) - 1.0));
  }
  r.checksum += x + y;
  // Module 8: procedure calls
  x = 1.0;
  y = 1.0;
  double z = 1.0;
  for (std::int64_t i = 0; i < n8; ++i) p3(x, y, &z);
  r.checksum += z;
  // Module 9: array references
  s.j = 1;
  s.k = 2;
  s.l = 3;
  e1[1] = 1.0;
  e1[2] = 2.0;
  e1[3] = 3.0;
  for (std::int64_t i = 0; i < n9; ++i) p0(s);
  r.checksum += e1[1] + e1[2] + e1[3];
  // Module 10: integer arithmetic
  j = 2;
  k = 3;
  for (std::int64_t i = 0; i < n10; ++i) {
    j = j + k;
    k = j + k;
    j = k - j;
    k = k - j - j;
  }
  // Module 11: standard functions
  x = 0.75;
  for (std::int64_t i = 0; i < n11; ++i) x = std::sqrt(std::exp(std::log(x) / kT1));
  r.checksum += x + double(j + k);
  return r;
}

}  // namespace navbox::latency
