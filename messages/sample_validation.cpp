#include "messages/sample_validation.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace navbox::link {

namespace {

template <std::size_t N>
bool all_finite(const double (&v)[N]) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool unit_norm(const double (&q)[4], double tolerance) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return std::abs(n - 1.0) <= tolerance;
}

}  // namespace

std::optional<LinkRejection> check_covariance(const double (&c)[36], double symmetry_tolerance) {
  double scale = 0.0;
  for (double x : c) scale = std::max(scale, std::abs(x));
  for (int r = 0; r < 6; ++r)
    for (int k = r + 1; k < 6; ++k)
      if (std::abs(c[6 * r + k] - c[6 * k + r]) > symmetry_tolerance * scale)
        return LinkRejection::kCovarianceNotSymmetric;
  Eigen::Matrix<double, 6, 6> m;
  for (int r = 0; r < 6; ++r)
    for (int k = 0; k < 6; ++k) m(r, k) = c[6 * r + k];
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(m);
  if (llt.info() != Eigen::Success) return LinkRejection::kCovarianceNotPd;
  // LLT accepts tiny or negative pivots lost in rounding only as failures of
  // the whole factorization; require every pivot clearly positive as well.
  const auto& l = llt.matrixLLT();
  for (int i = 0; i < 6; ++i)
    if (!(l(i, i) > 0.0) || !std::isfinite(l(i, i))) return LinkRejection::kCovarianceNotPd;
  return std::nullopt;
}

std::optional<LinkRejection> check(const DeltaPoseMsg& m, const SampleValidationOptions& o) {
  if (!all_finite(m.p_c1_c2_m) || !all_finite(m.q_c1_c2) || !all_finite(m.covariance))
    return LinkRejection::kNonFinite;
  if (m.keyframe_count < 0 || m.keyframe_count > estimation::DeltaPose::kMaxKeyframes)
    return LinkRejection::kKeyframeCount;
  if (m.seq_start == 0 || m.seq_end <= m.seq_start) return LinkRejection::kSeqOrder;
  for (std::int32_t i = 0; i < m.keyframe_count; ++i) {
    const std::uint64_t k = m.keyframes[i];
    if (k == 0 || k > m.seq_end) return LinkRejection::kKeyframeId;
  }
  if (!o.knows_line(m.line)) return LinkRejection::kUnknownLine;
  if (!unit_norm(m.q_c1_c2, o.quaternion_norm_tolerance)) return LinkRejection::kQuaternionNorm;
  return check_covariance(m.covariance, o.symmetry_tolerance);
}

std::optional<LinkRejection> check(const PrfObservationMsg& m, const SampleValidationOptions& o) {
  if (!all_finite(m.p_cam_prf_m) || !all_finite(m.q_cam_prf) || !all_finite(m.covariance))
    return LinkRejection::kNonFinite;
  if (m.seq == 0) return LinkRejection::kSeqOrder;
  if (!o.knows_line(m.line)) return LinkRejection::kUnknownLine;
  if (!unit_norm(m.q_cam_prf, o.quaternion_norm_tolerance)) return LinkRejection::kQuaternionNorm;
  return check_covariance(m.covariance, o.symmetry_tolerance);
}

}  // namespace navbox::link
