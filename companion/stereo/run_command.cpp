// navbox-stereo run: start-up (source, calibration, rectifier, backend,
// outputs), the loop, the report.
#include "companion/stereo/run_command.hpp"

#include <time.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>

#include "companion/stereo/calibration/calibration_error.hpp"
#include "companion/stereo/calibration/stereo_calibration_file.hpp"
#include "companion/stereo/calibration/stereo_rectifier.hpp"
#include "companion/stereo/daemon/dds_stereo_publisher.hpp"
#include "companion/stereo/daemon/disparity_backend_choice.hpp"
#include "companion/stereo/daemon/png_stereo_writer.hpp"
#include "companion/stereo/daemon/run_report.hpp"
#include "companion/stereo/daemon/stereo_loop.hpp"
#include "companion/stereo/source/euroc_frame_source.hpp"
#include "hal/linux/monotonic_deadline.hpp"
#include "messages/loopback_config.hpp"

namespace navbox::stereo {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true, std::memory_order_relaxed); }

int fail(const std::string& message) {
  std::fprintf(stderr, "navbox-stereo run: %s\n", message.c_str());
  return 2;
}

/// The frame source the command line names; nullptr with what to do in
/// `error`. A new source kind is made here.
std::unique_ptr<StereoFrameSource> open_frame_source(const RunCommandOptions& o,
                                                     std::string& error) {
  const std::string& kind = o.source.front();
  if (kind == "euroc") {
    if (o.source.size() != 2) {
      error =
          "--source euroc needs the dataset folder: --source euroc DIR (mav0 or the folder holding "
          "it)";
      return nullptr;
    }
    ReplayPace pace;
    if (o.as_fast_as_possible) {
      pace.mode = ReplayPace::Mode::kAsFastAsPossible;
    } else if (o.rate_hz > 0.0) {
      pace.mode = ReplayPace::Mode::kFixedRate;
      pace.rate_hz = o.rate_hz;
    }
    try {
      return std::make_unique<EurocFrameSource>(o.source[1], pace);
    } catch (const DatasetError& e) {
      error = std::string(e.what()) +
              "; give --source euroc the folder of an EuRoC/ASL recording (mav0 or its parent)";
      return nullptr;
    }
  }
  if (kind == "sim") {
    // Two mock::MockCamera with the simulator's rendered sensors, behind a
    // CameraPairFrameSource (source/camera_pair_frame_source.hpp).
    error =
        "--source sim (the simulator's rendered cameras at rt/navbox/sim_camera_pose) is not built "
        "into this "
        "navbox-stereo; use --source euroc DIR";
    return nullptr;
  }
  error = "--source " + kind + " is not a source: use 'euroc DIR' or 'sim'";
  return nullptr;
}

/// The calibration file the command line names or the source implies.
std::string calibration_path(const RunCommandOptions& o) {
  if (!o.calibration_path.empty()) return o.calibration_path;
  if (o.source.front() == "euroc" && o.source.size() == 2) return o.source[1];
  return {};
}

}  // namespace

int run_run_command(const RunCommandOptions& o) {
  const auto simd = parse_simd_path(o.simd);
  if (!simd)
    return fail("--simd " + o.simd + " is not a path: use auto, avx2, sse2, neon or scalar");
  const auto backend_kind = parse_backend_kind(o.backend);
  if (!backend_kind)
    return fail("--backend " + o.backend + " is not a backend: use cpu or offload");
  if (o.depth_every < 1) return fail("--depth-every must be 1 or more");
  if (o.source.empty()) return fail("--source is required: --source euroc DIR");

  std::string error;
  std::unique_ptr<StereoFrameSource> source = open_frame_source(o, error);
  if (!source) return fail(error);

  const std::string calib = calibration_path(o);
  if (calib.empty()) return fail("--calib is required for --source " + o.source.front());
  std::unique_ptr<StereoRectifier> rectifier;
  try {
    rectifier = std::make_unique<StereoRectifier>(read_stereo_calibration(calib),
                                                  RectificationOptions{o.alpha});
  } catch (const CalibrationError& e) {
    return fail(std::string(e.what()) +
                "; give --calib a Kalibr camchain YAML (cam0, cam1) or an EuRoC folder with "
                "cam0/cam1 sensor.yaml "
                "of this camera pair");
  }
  const cv::Size size = rectifier->image_size();

  SgmOptions sgm = o.sgm;
  sgm.simd = *simd;
  std::unique_ptr<DisparityBackend> backend =
      make_disparity_backend(*backend_kind, size.width, size.height, o.disparities, sgm,
                             o.accelerator_path, error);
  if (!backend) return fail(error);

  std::unique_ptr<PngStereoWriter> png;
  if (!o.png_dir.empty()) {
    if (std::string e = prepare_png_dir(o.png_dir); !e.empty()) return fail(e);
    png = std::make_unique<PngStereoWriter>(o.png_dir, size.width, size.height, o.disparities);
  }

  StereoPublisherOptions pub_options;
  pub_options.domain_id = o.domain_id;
  pub_options.config_xml = o.loopback ? link::loopback_config_xml() : std::string();
  pub_options.width_px = size.width;
  pub_options.height_px = size.height;
  pub_options.fx_px = rectifier->fx_px();
  pub_options.baseline_m = rectifier->baseline_m();
  pub_options.disparities = o.disparities;
  pub_options.depth_every = o.depth_every;
  DdsStereoPublisher publisher(pub_options);
  if (const hal::Status s = publisher.open(); !s) {
    std::fprintf(stderr,
                 "navbox-stereo run: cannot start DDS on domain %u: %s: %s (check --domain, "
                 "CYCLONEDDS_URI, or "
                 "try --loopback)\n",
                 o.domain_id, s.what, publisher.error_detail());
    return 1;
  }

  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  if (o.wait_for_reader_s > 0.0 && !publisher.wait_for_readers(o.wait_for_reader_s, g_stop)) {
    std::fprintf(stderr, "navbox-stereo run: no reader of %s after %.1f s; publishing anyway\n",
                 link::topic_name(link::StereoTopic::kDisparity), o.wait_for_reader_s);
  }

  std::vector<StereoOutput*> outputs{&publisher};
  if (png) outputs.push_back(png.get());
  StereoLoopOptions loop_options;
  loop_options.progress_period_s = o.progress_period_s;
  loop_options.max_pairs = o.max_pairs;
  StereoLoop loop(*source, *rectifier, *backend, outputs, loop_options);
  std::fprintf(stderr,
               "navbox-stereo run: %s source, %dx%d px, fx %.1f px, baseline %.4f m, backend %s, "
               "DDS domain %u\n",
               source->name(), size.width, size.height, rectifier->fx_px(), rectifier->baseline_m(),
               backend->name(), o.domain_id);

  const CpuTime cpu0 = process_cpu_time();
  const std::int64_t t0_ns = hal::linux_port::monotonic_now_ns();
  loop.run(g_stop);
  const double wall_s = double(hal::linux_port::monotonic_now_ns() - t0_ns) * 1e-9;
  const CpuTime cpu1 = process_cpu_time();

  RunFacts facts;
  facts.source = source->name();
  facts.source_path = o.source.size() > 1 ? o.source[1] : std::string();
  facts.calibration = calib;
  facts.backend = backend->name();
  facts.simd =
      std::string(simd_path_name(*simd == SimdPath::kAuto ? resolve_simd_path(*simd) : *simd));
  facts.width_px = size.width;
  facts.height_px = size.height;
  facts.disparities = o.disparities;
  facts.threads = sgm.threads;
  facts.depth_every = o.depth_every;
  facts.fx_px = rectifier->fx_px();
  facts.baseline_m = rectifier->baseline_m();
  facts.wall_s = wall_s;
  facts.cpu = {cpu1.user_s - cpu0.user_s, cpu1.system_s - cpu0.system_s};
  facts.depth_samples = publisher.counters().depth;
  facts.write_failures = publisher.counters().write_failures;
  const nlohmann::json report = make_run_report(facts, loop.counters(), loop.series());
  print_run_summary(report);
  if (!o.json_path.empty()) {
    std::ofstream f(o.json_path);
    f << report.dump(2) << '\n';
    if (!f) {
      std::fprintf(stderr,
                   "navbox-stereo run: cannot write %s; give --json a path you can write to\n",
                   o.json_path.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace navbox::stereo
