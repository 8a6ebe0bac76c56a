// Cost of the UD covariance operations of the Local Reference filter at the
// production capacity (99 states = 15 main + 14 slots of 6, 40 noise
// channels), float and double, with the naive dense-P prediction of the same
// size as the in-run baseline. The k-scan (BM_*Propagation/k, n = 15 + 6k)
// shows the UD propagation growing linearly with the number of slots and the
// dense one cubically.
//
// Operations that change the state size are timed per call (manual time,
// steady clock) on a fresh copy of the same starting factor; the copy is not
// timed. On a shared machine run with --benchmark_repetitions=5 and read the
// "_min" rows (minimum over the repetitions, added to every benchmark).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "rt_core/math/ud_covariance.hpp"
#include "rt_core/math/vector_update.hpp"
#include "sim/scenarios/dense_covariance.hpp"
#include "tests/unit/math/random_predictions.hpp"

namespace {

using navbox::test::kMain;
using navbox::test::kSlot;
using navbox::test::PredictionSpec;
using navbox::test::Rng;
using navbox::test::slot_index;

constexpr int kCapacity = 99;
constexpr int kMaxNoise = 40;
template <typename S>
using Ud = navbox::math::UdCovariance<S, kCapacity, kMaxNoise>;
template <typename S>
using Dense = navbox::reference::DenseCovariance<S, kCapacity, kMaxNoise>;

template <typename Cov>
std::unique_ptr<Cov> make_cov(int n, std::uint64_t seed) {
  Rng rng(seed);
  auto cov = std::make_unique<Cov>();
  if (!cov->initialize(navbox::test::random_psd(rng, n).template cast<typename Cov::Scalar>())) {
    return nullptr;
  }
  return cov;
}

/// Times `op(work)` on a fresh copy of `saved` per iteration.
template <typename Cov, typename Op>
void timed_on_copy(benchmark::State& state, const Cov& saved, Op op) {
  auto work = std::make_unique<Cov>(saved);
  bool ok = true;
  for (auto _ : state) {
    *work = saved;
    benchmark::ClobberMemory();
    const auto t0 = std::chrono::steady_clock::now();
    ok = op(*work) && ok;
    benchmark::ClobberMemory();
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
  if (!ok) state.SkipWithError("operation refused");
  state.counters["n"] = double(saved.size());
}

/// Plain propagation (15 computed rows, slots copied), k = state.range(0) slots.
template <typename Cov>
void BM_Propagation(benchmark::State& state) {
  const int n = slot_index(int(state.range(0)));
  auto cov = make_cov<Cov>(n, 1);
  Rng rng(2);
  if (!cov || !navbox::test::fill(navbox::test::random_propagation(rng, n), cov->prediction())) {
    state.SkipWithError("setup failed");
    return;
  }
  bool ok = true;
  for (auto _ : state) {
    ok = cov->predict() && ok;
    benchmark::ClobberMemory();
  }
  if (!ok) state.SkipWithError("predict refused");
  state.counters["n"] = double(n);
}

template <typename S>
void BM_UdPropagation(benchmark::State& state) {
  BM_Propagation<Ud<S>>(state);
}
template <typename S>
void BM_DensePropagation(benchmark::State& state) {
  BM_Propagation<Dense<S>>(state);
}

/// A prediction described by `spec`, from a factor of spec.old_size.
template <typename Cov>
void bench_prediction(benchmark::State& state, const PredictionSpec& spec) {
  auto cov = make_cov<Cov>(spec.old_size, 3);
  if (!cov || !navbox::test::fill(spec, cov->prediction())) {
    state.SkipWithError("setup failed");
    return;
  }
  timed_on_copy(state, *cov, [](Cov& c) { return c.predict(); });
}

template <typename S>
void BM_UdCloneInPrediction(benchmark::State& state) {
  Rng rng(4);
  bench_prediction<Ud<S>>(state, navbox::test::random_clone_prediction(rng, kCapacity - kSlot));
}

template <typename S>
void BM_UdMarginalizeOldest(benchmark::State& state) {
  bench_prediction<Ud<S>>(state, navbox::test::marginalization(kCapacity, 13));
}

template <typename S>
void BM_UdMarginalizeNewest(benchmark::State& state) {
  bench_prediction<Ud<S>>(state, navbox::test::marginalization(kCapacity, 0));
}

template <typename S>
void BM_UdReferenceSwitch(benchmark::State& state) {
  Rng rng(5);
  bench_prediction<Ud<S>>(state, navbox::test::reference_switch(rng, kCapacity, 7));
}

template <typename S>
void BM_DenseCloneInPrediction(benchmark::State& state) {
  Rng rng(4);
  bench_prediction<Dense<S>>(state, navbox::test::random_clone_prediction(rng, kCapacity - kSlot));
}

/// 6-D delta-pose-like update: H on two slots (2 and 11), full R, gate on.
template <typename Cov>
void bench_delta_pose_update(benchmark::State& state) {
  using S = typename Cov::Scalar;
  auto cov = make_cov<Cov>(kCapacity, 6);
  if (!cov) {
    state.SkipWithError("setup failed");
    return;
  }
  Rng rng(7);
  navbox::math::MeasurementRows<S, kCapacity> h0;
  h0.setZero();
  h0.block(0, slot_index(2), 6, kSlot) = navbox::test::randn(rng, 6, kSlot).cast<S>();
  h0.block(0, slot_index(11), 6, kSlot) = -navbox::test::randn(rng, 6, kSlot).cast<S>();
  const Eigen::Matrix<S, 6, 6> r = (1e-2 * navbox::test::random_psd(rng, 6)).cast<S>();
  const Eigen::Matrix<S, 6, 1> y = (1e-2 * navbox::test::randn(rng, 6, 1)).cast<S>();
  auto h = std::make_unique<navbox::math::MeasurementRows<S, kCapacity>>();
  auto delta = std::make_unique<Eigen::Matrix<S, kCapacity, 1>>();
  timed_on_copy(state, *cov, [&](Cov& c) {
    *h = h0;
    delta->setZero();
    const auto res = navbox::math::vector_update(c, *h, 6, y, r, 1e6, *delta);
    return res.status == navbox::math::UpdateStatus::kApplied;
  });
}

template <typename S>
void BM_UdDeltaPoseUpdate(benchmark::State& state) {
  bench_delta_pose_update<Ud<S>>(state);
}
template <typename S>
void BM_DenseDeltaPoseUpdate(benchmark::State& state) {
  bench_delta_pose_update<Dense<S>>(state);
}

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

#define NAVBOX_BENCH_BOTH(fn)              \
  BENCHMARK_TEMPLATE(fn, double)           \
      ->Unit(benchmark::kMicrosecond)      \
      ->UseManualTime()                    \
      ->ComputeStatistics("min", minimum); \
  BENCHMARK_TEMPLATE(fn, float)            \
      ->Unit(benchmark::kMicrosecond)      \
      ->UseManualTime()                    \
      ->ComputeStatistics("min", minimum)

#define NAVBOX_BENCH_SCAN(fn)              \
  BENCHMARK_TEMPLATE(fn, double)           \
      ->DenseRange(0, 14)                  \
      ->Unit(benchmark::kMicrosecond)      \
      ->ComputeStatistics("min", minimum); \
  BENCHMARK_TEMPLATE(fn, float)            \
      ->DenseRange(0, 14)                  \
      ->Unit(benchmark::kMicrosecond)      \
      ->ComputeStatistics("min", minimum)

// Full capacity (k = 14) is the last point of each scan.
NAVBOX_BENCH_SCAN(BM_UdPropagation);
NAVBOX_BENCH_SCAN(BM_DensePropagation);
NAVBOX_BENCH_BOTH(BM_UdCloneInPrediction);
NAVBOX_BENCH_BOTH(BM_UdMarginalizeOldest);
NAVBOX_BENCH_BOTH(BM_UdMarginalizeNewest);
NAVBOX_BENCH_BOTH(BM_UdReferenceSwitch);
NAVBOX_BENCH_BOTH(BM_UdDeltaPoseUpdate);
NAVBOX_BENCH_BOTH(BM_DenseCloneInPrediction);
NAVBOX_BENCH_BOTH(BM_DenseDeltaPoseUpdate);

}  // namespace

BENCHMARK_MAIN();
