#include "companion/stereo/daemon/run_report.hpp"

#include <sys/resource.h>

#include <cstdio>

namespace navbox::stereo {
namespace {

double seconds(const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; }

nlohmann::json percentiles(const SampleSeries& s) {
  return {
      {"p50", s.percentile(50)}, {"p99", s.percentile(99)}, {"max", s.max()}, {"frames", s.size()}};
}

}  // namespace

CpuTime process_cpu_time() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return {seconds(u.ru_utime), seconds(u.ru_stime)};
}

nlohmann::json make_run_report(const RunFacts& f, const StereoLoopCounters& c,
                               const StereoLoopSeries& s) {
  nlohmann::json lost = nlohmann::json::object();
  for (std::size_t i = 0; i < kLossReasonCount; ++i)
    lost[loss_reason_name(LossReason(i))] = c.lost[i];
  const double cpu_s = f.cpu.user_s + f.cpu.system_s;
  nlohmann::json per_frame = nlohmann::json::array();
  const std::vector<double> seq = s.trigger_seq.values();
  const std::vector<double> density = s.density_percent.values();
  for (std::size_t i = 0; i < seq.size() && i < density.size(); ++i) {
    per_frame.push_back({{"trigger_seq", std::uint64_t(seq[i])}, {"density_percent", density[i]}});
  }
  return {
      {"source", {{"kind", f.source}, {"path", f.source_path}}},
      {"calibration", f.calibration},
      {"backend", f.backend},
      {"simd", f.simd},
      {"width_px", f.width_px},
      {"height_px", f.height_px},
      {"disparities", f.disparities},
      {"threads", f.threads},
      {"depth_every", f.depth_every},
      {"fx_px", f.fx_px},
      {"baseline_m", f.baseline_m},
      {"frames_in", c.pairs_in},
      {"frames_out", c.pairs_out},
      {"lost_total", c.lost_total()},
      {"lost", lost},
      {"missing_triggers", c.missing_triggers},
      {"source_timeouts", c.source_timeouts},
      {"longest_source_gap_ms", c.longest_source_gap_ms},
      {"backend_down_events", c.backend_down_events},
      {"backend_timeouts", c.backend_timeouts},
      {"output_failures", c.output_failures},
      {"dds_write_failures", f.write_failures},
      {"depth_samples", f.depth_samples},
      {"stages_ms_median",
       {{"capture", s.capture_ms.percentile(50)},
        {"rectify", s.rectify_ms.percentile(50)},
        {"match", s.match_ms.percentile(50)},
        {"publish", s.publish_ms.percentile(50)}}},
      {"latency_ms", percentiles(s.latency_ms)},
      {"wall_s", f.wall_s},
      {"rate_hz", f.wall_s > 0.0 ? double(c.pairs_out) / f.wall_s : 0.0},
      {"cpu",
       {{"user_s", f.cpu.user_s},
        {"system_s", f.cpu.system_s},
        {"cores_busy", f.wall_s > 0.0 ? cpu_s / f.wall_s : 0.0}}},
      {"density_percent",
       {{"median", s.density_percent.percentile(50)},
        {"min", s.density_percent.percentile(0)},
        {"max", s.density_percent.max()}}},
      {"frames", per_frame},
  };
}

void print_run_summary(const nlohmann::json& r) {
  std::printf("navbox-stereo run: %s, %dx%d px, %d disparities, backend %s (%s), %d threads\n",
              r["source"]["kind"].get<std::string>().c_str(), r["width_px"].get<int>(),
              r["height_px"].get<int>(), r["disparities"].get<int>(),
              r["backend"].get<std::string>().c_str(), r["simd"].get<std::string>().c_str(),
              r["threads"].get<int>());
  std::printf(
      "  frames in %llu, out %llu, lost %llu %s, missing triggers %llu, source timeouts %llu\n",
      r["frames_in"].get<unsigned long long>(), r["frames_out"].get<unsigned long long>(),
      r["lost_total"].get<unsigned long long>(), r["lost"].dump().c_str(),
      r["missing_triggers"].get<unsigned long long>(),
      r["source_timeouts"].get<unsigned long long>());
  const auto& st = r["stages_ms_median"];
  const auto& lat = r["latency_ms"];
  std::printf(
      "  %.1f Hz over %.1f s; median capture %.2f ms, rectify %.2f ms, match %.2f ms, publish %.2f "
      "ms\n",
      r["rate_hz"].get<double>(), r["wall_s"].get<double>(), st["capture"].get<double>(),
      st["rectify"].get<double>(), st["match"].get<double>(), st["publish"].get<double>());
  std::printf(
      "  trigger->disparity latency p50 %.1f ms, p99 %.1f ms, max %.1f ms; CPU %.2f cores\n",
      lat["p50"].get<double>(), lat["p99"].get<double>(), lat["max"].get<double>(),
      r["cpu"]["cores_busy"].get<double>());
  std::printf("  valid disparities per frame: median %.1f %%, min %.1f %%, max %.1f %%\n",
              r["density_percent"]["median"].get<double>(),
              r["density_percent"]["min"].get<double>(), r["density_percent"]["max"].get<double>());
}

}  // namespace navbox::stereo
