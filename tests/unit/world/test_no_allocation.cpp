// Steady-state ticks of the world and its sensors do not touch the heap
// (24 h runs; the same rule as the RT threads). Counts global operator new
// calls made while a whole sensor suite runs.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "sim/world/baro_model.hpp"
#include "sim/world/camera_trigger.hpp"
#include "sim/world/imu_model.hpp"
#include "sim/world/keyframe_vo_sensor.hpp"
#include "sim/world/landmark_flight.hpp"
#include "sim/world/prf_sensor.hpp"
#include "sim/world/thesis_flight.hpp"
#include "world_test_util.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free; GCC cannot see that across the
// replaceable functions and warns.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace navbox::sim {
namespace {

struct AllocationCounter {
  AllocationCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationCounter() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST(NoAllocation, LandmarkFlightWithAllSensors) {
  LandmarkFlight flight(1, 180.0);
  ImuModel imu(ImuNoise::paper4_table1(), 180.0, 11);
  CameraTrigger trigger(CameraTriggerOptions{.rate_hz = 5.0});
  KeyframeVoOptions vo_options = KeyframeVoOptions::paper4_table1();
  vo_options.delay_ns = 250'000'000;
  KeyframeVoSensor vo(vo_options, 12);
  PrfSensorOptions prf_options;
  prf_options.delay_ns = 250'000'000;
  PrfSensor prf(prf_options, flight.landmarks(), 13);
  BaroModel baro(BaroOptions{}, 14);
  double sink = 0.0;
  long measurements = 0;
  auto tick = [&] {
    const TruthState& s = flight.step();
    sink += imu.measure(s).f_body_mps2.z();
    if (auto b = baro.update(s)) sink += b->height_m;
    if (auto ev = trigger.update(flight.previous(), s)) {
      vo.on_trigger(*ev, trigger.last_truth());
      prf.on_trigger(*ev, trigger.last_truth());
    }
    while (auto m = vo.poll(s.t_ns)) {
      sink += m->p_c1_c2.x();
      ++measurements;
    }
    while (auto o = prf.poll(s.t_ns)) {
      sink += o->p_cam_prf.x();
      ++measurements;
    }
  };
  for (int i = 0; i < 1800; ++i) tick();  // warm-up: 10 s
  const auto start = std::chrono::steady_clock::now();
  const int ticks = 180 * (test::kOptimizedBuild ? 600 : 60);
  long allocations = 0;
  {
    AllocationCounter counter;
    for (int i = 0; i < ticks; ++i) tick();
    allocations = counter.count();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "[world speed] LandmarkFlight + IMU + baro + trigger + VO + PRF at 180 Hz: %.2f Mticks/s "
      "(%.0f ns/tick), %ld measurements\n",
      ticks / wall * 1e-6, wall / ticks * 1e9, measurements);
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(measurements, ticks / 40);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(NoAllocation, ThesisFlightWithAllSensors) {
  const double rate_hz = test::kOptimizedBuild ? 1000.0 : 250.0;
  ThesisFlight flight(1, rate_hz);
  ImuModel imu(ImuNoise::adis16407(), rate_hz, 11);
  CameraTrigger trigger(CameraTriggerOptions{.rate_hz = 9.5});
  KeyframeVoSensor vo(KeyframeVoOptions::paper3(), 12);
  BaroModel baro(BaroOptions{}, 14);
  double sink = 0.0;
  long allocations = 0;
  {
    AllocationCounter counter;
    while (!flight.finished()) {
      const TruthState& s = flight.step();
      sink += imu.measure(s).omega_body_radps.x();
      if (auto b = baro.update(s)) sink += b->height_m;
      if (auto ev = trigger.update(flight.previous(), s)) vo.on_trigger(*ev, trigger.last_truth());
      while (auto m = vo.poll(s.t_ns)) sink += m->p_c1_c2.x();
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace navbox::sim
