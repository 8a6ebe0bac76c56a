// UdCovariance against the dense reference for every kind of generalized
// prediction of the Local Reference filter: propagation, cloning (also near
// singular), marginalization of any subset, PRF augmentation, reference
// switches, mixed triples below the peak, the peak hint, full capacity and
// long random sequences.
#include "tests/unit/math/ud_covariance_fixture.hpp"

namespace navbox::test {
namespace {

TYPED_TEST(UdCovarianceTest, Propagation) {
  for (int trial = 0; trial < 15; ++trial) {
    const int n = slot_index(trial);
    this->init(random_psd(this->rng, n));
    for (int step = 0; step < 5; ++step) {
      this->predict(random_propagation(this->rng, n));
      EXPECT_LT(this->err(), this->kTol) << "n=" << n << " step=" << step;
    }
  }
}

TYPED_TEST(UdCovarianceTest, CloneInPrediction) {
  for (int trial = 0; trial < 14; ++trial) {
    const int n = slot_index(trial);
    this->init(random_psd(this->rng, n));
    this->predict(random_clone_prediction(this->rng, n));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n;
    this->predict(random_propagation(this->rng, n + kSlot));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n;
  }
}

// Right after a noise-free clone over a tiny time the covariance is
// (near-)singular: the clone equals p and attitude of the main state. Inputs
// are rounded to S for the reference as well: 1 + 1e-6 f keeps only ~6 % of
// the 1e-6 f in float, so otherwise the problems themselves would differ.
TYPED_TEST(UdCovarianceTest, CloneNearSingular) {
  using S = TypeParam;
  const Eigen::MatrixXd zero_g = Eigen::MatrixXd::Zero(kMain, kMain);
  const Eigen::VectorXd zero_q = Eigen::VectorXd::Zero(kMain);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = slot_index(trial % 6);
    const bool exact = trial % 2 == 1;  // Phi = I and Q = 0: exactly singular
    this->init(random_psd(this->rng, n).template cast<S>().template cast<double>());
    this->reset_delta();
    const Eigen::MatrixXd phi1 =
        exact ? Eigen::MatrixXd::Identity(kMain, kMain) : tiny_transition(this->rng, 1e-6);
    const Eigen::MatrixXd phi2 =
        exact ? Eigen::MatrixXd::Identity(kMain, kMain) : tiny_transition(this->rng, 1e-6);
    const Eigen::VectorXd q2 = exact ? zero_q : random_q(this->rng, kMain, 1e-12);
    this->predict(rounded_to<S>(
        clone_prediction(n, phi1, phi2, zero_g, zero_q, randn(this->rng, kMain, kMain), q2)));
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial;
    EXPECT_TRUE(this->ud->valid());
    // Delta-pose-like updates on the (near-)singular difference main - clone.
    for (int a = 0; a < 3; ++a) {
      Eigen::VectorXd h = Eigen::VectorXd::Zero(n + kSlot);
      h(a) = 1.0;
      h(kMain + a) = -1.0;
      h(4) = 0.25;  // and a little of the velocity, which is not degenerate
      EXPECT_TRUE(this->update(h, 0x1p-7, 0x1p-13));  // exact in float
    }
    this->predict(rounded_to<S>(random_clone_prediction(this->rng, n + kSlot)));
    this->predict(rounded_to<S>(random_propagation(this->rng, n + 2 * kSlot)));
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial;
    // The correction in float: a float factor of P ~ 1 cannot hold the 1e-12
    // variance of main - clone (its U entries round at 6e-8), so the part of
    // the gain along that direction is coarse; P itself stays within 1e-4.
    const double delta_tol = std::is_same_v<S, double> ? 1e-8 : 3e-2;
    EXPECT_LT(this->delta_err(), delta_tol) << "trial " << trial;
    EXPECT_TRUE(this->ud->valid());
  }
}

TYPED_TEST(UdCovarianceTest, Marginalization) {
  for (int trial = 0; trial < 12; ++trial) {
    const int n = trial < 3 ? kCapacity : slot_index(uniform_int(this->rng, 1, 14));
    const int slots = slot_count(n);
    const int which[3] = {0, slots / 2, slots - 1};  // newest, middle, oldest
    this->init(random_psd(this->rng, n));
    this->predict(random_propagation(this->rng, n));
    this->predict(marginalization(n, which[trial % 3]));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " slot " << which[trial % 3];
    EXPECT_EQ(this->ud->size(), n - kSlot);
  }
}

// States no row uses are marginalized by rank-one updates before the
// triangularization, several sweeps of up to six at a time: any subset (the
// main state's, scattered, whole slots, all but one), singular factors
// included, with the main rows computed in the same prediction or not.
TYPED_TEST(UdCovarianceTest, MarginalizationOfAnySubset) {
  for (int trial = 0; trial < 24; ++trial) {
    const int n = trial < 4 ? kCapacity : slot_index(uniform_int(this->rng, 1, 14));
    this->init(trial % 3 == 2 ? random_singular_psd(this->rng, n, 4, 3) : random_psd(this->rng, n));
    const int keep_count = trial == 1 ? 1 : uniform_int(this->rng, 1, n - 1);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[std::size_t(i)] = i;
    std::shuffle(order.begin(), order.end(), this->rng);
    std::vector<bool> kept(static_cast<std::size_t>(n), false);
    for (int i = 0; i < keep_count; ++i) kept[std::size_t(order[std::size_t(i)])] = true;
    PredictionSpec spec;
    spec.old_size = n;
    spec.g.resize(0, 0);
    spec.q.resize(0);
    const bool computed = trial % 2 == 0 && kept[0];
    spec.phi.resize(computed ? 1 : 0, n);
    if (computed) {  // one computed row from the kept states: x0 + 0.5 x_last kept
      spec.phi.setZero();
      spec.phi(0, 0) = 1.0;
      for (int i = n - 1; i > 0; --i) {
        if (kept[std::size_t(i)]) {
          spec.phi(0, i) = 0.5;
          break;
        }
      }
    }
    for (int i = computed ? 1 : 0; i < n; ++i) {
      if (kept[std::size_t(i)]) spec.copy_from.push_back(i);
    }
    spec.new_size = spec.computed() + int(spec.copy_from.size());
    this->predict(spec);
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " n=" << n << " kept " << keep_count;
    EXPECT_TRUE(this->ud->valid());
    EXPECT_EQ(this->ud->size(), spec.new_size);
  }
}

TYPED_TEST(UdCovarianceTest, PrfAugmentation) {
  for (int trial = 0; trial < 14; ++trial) {
    const int n = slot_index(trial);
    this->init(random_psd(this->rng, n));
    const int from = trial == 0 ? -1 : uniform_int(this->rng, -1, trial - 1);
    this->predict(prf_augmentation(this->rng, n, from));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " from " << from;
    this->predict(random_propagation(this->rng, n + kSlot));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " from " << from;
  }
}

TYPED_TEST(UdCovarianceTest, ReferenceSwitch) {
  for (int trial = 0; trial < 14; ++trial) {
    const int n = slot_index(trial + 1);
    this->init(random_psd(this->rng, n));
    const int to = uniform_int(this->rng, 0, trial);
    this->predict(reference_switch(this->rng, n, to));
    EXPECT_LT(this->err(), this->kTol) << "n=" << n << " new reference " << to;
  }
}

// A switch-like prediction whose rows at the top are not triangularized:
// copies of the newest slots at the top, below them each other slot as two
// noise-free triples B x_i + C x_ref (B random and invertible, or singular
// for one triple, which must then be triangularized), the reference hinted to
// the peak and marginalized, the main state computed with noise; singular
// factors included.
TYPED_TEST(UdCovarianceTest, MixedTriplesBelowThePeak) {
  for (int trial = 0; trial < 24; ++trial) {
    const int slots = trial < 4 ? 14 : uniform_int(this->rng, 2, 14);
    const int n = slot_index(slots);
    this->init(trial % 3 == 2 ? random_singular_psd(this->rng, n, 4, 3) : random_psd(this->rng, n));
    const int reference = uniform_int(this->rng, 0, slots - 1);
    const int copied = uniform_int(this->rng, 0, slots - 1);  // of the other slots, the last ones
    const int singular_triple = trial % 4 == 1 ? uniform_int(this->rng, 0, 2 * slots) : -1;
    std::vector<int> others;
    for (int k = 0; k < slots; ++k) {
      if (k != reference) others.push_back(k);
    }
    const int mixed = int(others.size()) - std::min(copied, int(others.size()));
    PredictionSpec spec;
    spec.old_size = n;
    spec.new_size = n - kSlot;
    spec.phi = Eigen::MatrixXd::Zero(kMain + kSlot * mixed, n);
    spec.phi.topLeftCorner(kMain, kMain) = random_transition(this->rng);
    spec.phi.block(0, slot_index(reference), kMain, kSlot) = 0.3 * randn(this->rng, kMain, kSlot);
    spec.g = Eigen::MatrixXd::Zero(spec.phi.rows(), kMain);
    spec.g.topRows(kMain) = randn(this->rng, kMain, kMain);
    spec.q = random_q(this->rng, kMain, 1e-3);
    int triple = 0;
    for (int j = 0; j < mixed; ++j) {
      const int row = kMain + kSlot * j, col = slot_index(others[std::size_t(j)]);
      for (int h = 0; h < 2; ++h, ++triple) {
        Eigen::MatrixXd b = Eigen::MatrixXd::Identity(3, 3) + 0.5 * randn(this->rng, 3, 3);
        if (triple == singular_triple) b.row(2) = b.row(0) + b.row(1);
        spec.phi.block(row + 3 * h, col + 3 * h, 3, 3) = b;
        spec.phi.block(row + 3 * h, slot_index(reference), 3, kSlot) = 0.3 * randn(this->rng, 3, kSlot);
      }
    }
    for (int j = mixed; j < int(others.size()); ++j) {
      for (int a = 0; a < kSlot; ++a) spec.copy_from.push_back(slot_index(others[std::size_t(j)]) + a);
    }
    for (int a = 0; a < kSlot; ++a) spec.peak_hint.push_back(slot_index(reference) + a);
    this->predict(spec);
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " n=" << n << " reference " << reference
                                       << " copied " << copied << " singular " << singular_triple;
    EXPECT_TRUE(this->ud->valid());
    this->predict(random_propagation(this->rng, n - kSlot));
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " after a propagation";
  }
}

// The peak hint reorders the old factor (adjacent swaps) before the
// triangularization; the result must not depend on it: any states, in any
// order, repeated, the main state's, the peak's own, with and without
// zero-variance states.
TYPED_TEST(UdCovarianceTest, PeakHintChangesNothing) {
  for (int trial = 0; trial < 16; ++trial) {
    const int n = trial < 4 ? kCapacity : slot_index(uniform_int(this->rng, 0, 14));
    this->init(trial % 3 == 2 ? random_singular_psd(this->rng, n, 3, 2) : random_psd(this->rng, n));
    PredictionSpec spec = trial % 2 == 0 ? random_propagation(this->rng, n)
                                         : marginalization(n, uniform_int(this->rng, 0, std::max(0, slot_count(n) - 1)));
    if (slot_count(n) == 0 && trial % 2 == 1) spec = random_propagation(this->rng, n);
    const int hints = uniform_int(this->rng, 1, 6);
    for (int h = 0; h < hints; ++h) spec.peak_hint.push_back(uniform_int(this->rng, 0, n - 1));
    if (trial == 5) spec.peak_hint = {n - 1, n - 1, 0};
    this->predict(spec);
    EXPECT_LT(this->err(), this->kTol) << "trial " << trial << " n=" << n;
    EXPECT_TRUE(this->ud->valid());
  }
}

TYPED_TEST(UdCovarianceTest, FullCapacity) {
  const int n = kCapacity - kSlot;
  this->init(random_psd(this->rng, n));
  this->predict(random_clone_prediction(this->rng, n));
  ASSERT_EQ(this->ud->size(), kCapacity);
  EXPECT_LT(this->err(), this->kTol);
  for (int step = 0; step < 3; ++step) this->predict(random_propagation(this->rng, kCapacity));
  EXPECT_LT(this->err(), this->kTol);
  // No room for another slot: the description itself is refused.
  const PredictionSpec beyond = random_clone_prediction(this->rng, kCapacity);
  EXPECT_FALSE(apply(beyond, *this->ud));
  EXPECT_EQ(this->ud->size(), kCapacity);
  this->predict(reference_switch(this->rng, kCapacity, 13));
  this->predict(prf_augmentation(this->rng, kCapacity - kSlot, 4));
  EXPECT_LT(this->err(), this->kTol);
  this->predict(marginalization(kCapacity, 13));
  EXPECT_LT(this->err(), this->kTol);
}

// Long random sequences of every operation mixed with scalar updates, up to
// and at full capacity.
TYPED_TEST(UdCovarianceTest, LongRandomSequences) {
  for (int seed = 0; seed < 4; ++seed) {
    this->rng.seed(std::uint64_t(seed) * 7919U + 1U);
    this->init(random_psd(this->rng, slot_index(6)));
    this->reset_delta();
    double worst = 0.0;
    int largest = 0;
    constexpr int kSteps = 100;
    for (int step = 0; step < kSteps; ++step) {
      const int n = this->ud->size();
      const int slots = slot_count(n);
      const int op = uniform_int(this->rng, 0, 9);  // drifts up to capacity
      if (op <= 1) {
        this->predict(random_propagation(this->rng, n));
      } else if (op == 2 || op >= 8) {
        if (slots == 14) {
          this->predict(marginalization(n, 13));
          this->predict(random_clone_prediction(this->rng, n - kSlot));
        } else {
          this->predict(random_clone_prediction(this->rng, n));
        }
      } else if (op == 3 && slots > 0) {
        this->predict(marginalization(n, uniform_int(this->rng, 0, slots - 1)));
      } else if (op == 4 && slots < 14) {
        this->predict(prf_augmentation(this->rng, n, uniform_int(this->rng, -1, slots - 1)));
      } else if (op == 5 && slots > 1) {
        this->predict(reference_switch(this->rng, n, uniform_int(this->rng, 0, slots - 1)));
        this->reset_delta();  // the error state was transformed as well
      } else {
        for (int u = 0; u < 3; ++u) {
          EXPECT_TRUE(this->update(this->random_h(n), uniform(this->rng, -0.1, 0.1),
                                   uniform(this->rng, 1e-4, 1e-1)));
        }
        EXPECT_LT(this->delta_err(), this->kTol * 10) << "seed " << seed << " step " << step;
      }
      if (step % 3 == 0 || step == kSteps - 1) {  // O(n^3) each: every third step
        worst = std::max(worst, this->err());
        ASSERT_LT(worst, this->kTol) << "seed " << seed << " step " << step << " n=" << n;
      }
      largest = std::max(largest, this->ud->size());
    }
    EXPECT_EQ(largest, kCapacity) << "seed " << seed;
    EXPECT_TRUE(this->ud->valid());
  }
}

}  // namespace
}  // namespace navbox::test
