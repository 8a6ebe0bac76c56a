// No UdCovariance / vector_update operation allocates, at full capacity, in
// float and double: Eigen's run-time malloc guard (EIGEN_RUNTIME_NO_MALLOC,
// with eigen_assert made active in release builds too) and the counting global
// operator new (alloc_counter) must both stay silent.

// First, before any Eigen header: the counting malloc guard.
#include "tests/unit/eigen_no_malloc.hpp"
// Then the rest.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <thread>

#include "rt_core/math/ud_covariance.hpp"
#include "rt_core/math/vector_update.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/math/random_predictions.hpp"

namespace navbox::test {
namespace {

constexpr int kCapacity = 99;
constexpr int kMaxNoise = 40;

TEST(AllocCounter, CountsThisThreadOnly) {
  static int* volatile sink = nullptr;
  {
    executive::AllocationScope scope;
    sink = new int(3);
    delete sink;
    sink = new int[7];
    delete[] sink;
    EXPECT_EQ(scope.allocations(), 2U);
    EXPECT_EQ(scope.deallocations(), 2U);
  }
  std::atomic<bool> go{false}, done{false};
  std::thread other([&] {
    while (!go.load()) std::this_thread::yield();
    for (int i = 0; i < 50; ++i) {
      sink = new int(i);
      delete sink;
    }
    done.store(true);
  });
  std::size_t seen = 1;
  {
    executive::AllocationScope scope;
    go.store(true);
    while (!done.load()) std::this_thread::yield();
    seen = scope.allocations();
  }
  other.join();
  EXPECT_EQ(seen, 0U);
}

TEST(AllocCounter, EigenMallocGuardIsLive) {
  int eigen_failures = 0;
  {
    NoAllocScope scope;
    Eigen::MatrixXd m(8, 8);  // heap: must be seen by the guard
    m.setZero();
    eigen_failures = scope.eigen_failures();
  }
  EXPECT_GE(eigen_failures, 1);
}

/// Fixed-size record of results inside a no-allocation scope.
struct OkList {
  std::array<bool, 32> value{};
  int size = 0;
  void push_back(bool v) { value[std::size_t(size++)] = v; }
};

template <typename S>
class UdNoAllocTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(UdNoAllocTest, Scalars);

TYPED_TEST(UdNoAllocTest, EveryOperationAtFullCapacity) {
  using S = TypeParam;
  using Ud = math::UdCovariance<S, kCapacity, kMaxNoise>;
  using Rows = math::MeasurementRows<S, kCapacity>;
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  using Mat6 = Eigen::Matrix<S, 6, 6>;
  using Delta = Eigen::Matrix<S, kCapacity, 1>;

  // Everything that is allowed to allocate happens here, before the scope.
  Rng rng(5);
  auto ud = std::make_unique<Ud>();
  auto p = std::make_unique<Eigen::Matrix<S, kCapacity, kCapacity>>();
  p->setZero();
  p->topLeftCorner(kCapacity - kSlot, kCapacity - kSlot) =
      random_psd(rng, kCapacity - kSlot).cast<S>();
  auto dense = std::make_unique<typename Ud::Dense>();
  const Eigen::Matrix<S, kCapacity, 1> variances = Eigen::Matrix<S, kCapacity, 1>::Constant(S(0.5));
  const int full = kCapacity;
  const PredictionSpec clone = random_clone_prediction(rng, full - kSlot);
  const PredictionSpec propagate = random_propagation(rng, full);
  const PredictionSpec drop_oldest = marginalization(full, 13);
  const PredictionSpec drop_newest = marginalization(full, 0);
  const PredictionSpec drop_middle = marginalization(full, 6);
  const PredictionSpec prf = prf_augmentation(rng, full - kSlot, 3);
  const PredictionSpec zero_clone =
      clone_prediction(full - kSlot, Eigen::MatrixXd::Identity(kMain, kMain),
                       Eigen::MatrixXd::Identity(kMain, kMain), Eigen::MatrixXd::Zero(kMain, kMain),
                       Eigen::VectorXd::Zero(kMain), Eigen::MatrixXd::Zero(kMain, kMain),
                       Eigen::VectorXd::Zero(kMain));
  const PredictionSpec ref_switch = reference_switch(rng, full, 5);
  PredictionSpec bad = propagate;
  bad.q(0) = -1.0;
  Rows h = Rows::Zero();
  h.block(0, slot_index(2), 6, kSlot) = randn(rng, 6, kSlot).cast<S>();
  h.block(0, slot_index(9), 6, kSlot) = randn(rng, 6, kSlot).cast<S>();
  const Rows h0 = h;
  const Mat6 r = (1e-2 * random_psd(rng, 6)).cast<S>();
  Mat6 bad_r = r;
  bad_r(0, 1) += S(1);
  const Vec6 y = (0.01 * randn(rng, 6, 1)).cast<S>();
  const Vec6 outlier = Vec6::Constant(S(1e3));
  Delta delta = Delta::Zero();
  Eigen::Matrix<S, 6, 6> hph, block6;
  Eigen::Matrix<S, 3, 3> block3;
  Eigen::Matrix<S, kCapacity, 1> hs = Eigen::Matrix<S, kCapacity, 1>::Zero();
  hs(3) = S(1);
  hs(slot_index(4)) = S(-1);
  OkList ok;
  S sink = S(0);

  std::size_t allocations = 1;
  int eigen_failures = 1;
  {
    NoAllocScope scope;
    ok.push_back(ud->initialize_diagonal(variances, full));
    ok.push_back(ud->initialize(p->topLeftCorner(full - kSlot, full - kSlot)));
    ok.push_back(apply(clone, *ud) && ud->size() == full);
    ok.push_back(apply(propagate, *ud));
    ok.push_back(apply(propagate, *ud));
    ok.push_back(!apply(bad, *ud));  // refused
    ok.push_back(apply(drop_oldest, *ud) && ud->size() == full - kSlot);
    ok.push_back(apply(prf, *ud) && ud->size() == full);
    ok.push_back(apply(drop_newest, *ud));
    ok.push_back(apply(zero_clone, *ud));
    ok.push_back(apply(drop_middle, *ud));
    ok.push_back(apply(clone, *ud));
    ok.push_back(apply(ref_switch, *ud) && ud->size() == full - kSlot);
    ok.push_back(apply(clone, *ud) && ud->size() == full);
    ok.push_back(ud->scalar_update(hs.data(), S(0.1), S(1e-2), delta.data()));
    ok.push_back(!ud->scalar_update(hs.data(), S(0.1), S(-1), delta.data()));  // refused
    ud->project(h, 6, hph);
    auto res = math::vector_update(*ud, h, 6, y, r, 1e6, delta);
    ok.push_back(res.status == math::UpdateStatus::kApplied);
    h = h0;
    res = math::vector_update(*ud, h, 6, outlier, r, 16.8, delta);
    ok.push_back(res.status == math::UpdateStatus::kGateRejected);
    res = math::vector_update(*ud, h, 6, y, bad_r, 0.0, delta);
    ok.push_back(res.status == math::UpdateStatus::kNoiseNotSpd);
    res = math::vector_update(*ud, h, 3, y, r, 0.0, delta);
    ok.push_back(res.status == math::UpdateStatus::kApplied);
    for (int i = 0; i < full; ++i) sink += ud->variance(i) + ud->covariance(i, full - 1 - i);
    ud->template covariance_block<6, 6>(slot_index(3), slot_index(7), block6);
    ud->template covariance_block<3, 3>(6, 0, block3);
    ud->to_dense(*dense);
    ok.push_back(ud->valid());
    sink += ud->u(3, 40) + ud->d(17) + block6(1, 2) + block3(0, 0) + (*dense)(4, 5);
    allocations = scope.allocations();
    eigen_failures = scope.eigen_failures();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(eigen_failures, 0);
  for (int i = 0; i < ok.size; ++i) EXPECT_TRUE(ok.value[std::size_t(i)]) << "operation " << i;
  EXPECT_EQ(ok.size, 21);
  EXPECT_TRUE(std::isfinite(double(sink)));
}

}  // namespace
}  // namespace navbox::test
