// The command line of navbox-stereo run (run_command.hpp).
#include "companion/stereo/run_command.hpp"

namespace navbox::stereo {

CLI::App* add_run_command(CLI::App& app, RunCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "run",
      "The stereo daemon: frame pairs from a source -> rectification -> disparity backend (SGM) -> "
      "rt/navbox/stereo/left_rect and rt/navbox/stereo/disparity for every pair, "
      "rt/navbox/stereo/depth every "
      "Nth, over Cyclone DDS. Prints a progress line each second and a report at the end or on "
      "SIGINT/SIGTERM "
      "(clean stop). Exit status: 0 done or stopped, 1 DDS or report failure, 2 cannot start.");
  cmd->add_option("--source", o.source,
                  "where the pairs come from: 'euroc DIR' (a recorded EuRoC/ASL sequence: mav0 or "
                  "the folder "
                  "holding it) or 'sim' (the simulator's rendered cameras)")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--calib", o.calibration_path,
                  "the stereo calibration: a Kalibr camchain YAML file or an EuRoC folder with "
                  "cam0/cam1 sensor.yaml (default for --source euroc: DIR)");
  cmd->add_option(
         "--backend", o.backend,
         "disparity backend: cpu (SGM in this process) or offload (the accelerator process)")
      ->capture_default_str()
      ->check(CLI::IsMember({"cpu", "offload"}));
  cmd->add_option("--accelerator", o.accelerator_path,
                  "--backend offload: the accelerator program (default: navbox-stereo-accel in "
                  "the folder of navbox-stereo)");
  cmd->add_option("--disparities", o.disparities, "disparity count, a multiple of 16 (16..256)")
      ->capture_default_str();
  cmd->add_option("--threads", o.sgm.threads, "threads of the cpu matcher's pool")
      ->capture_default_str();
  cmd->add_option("--simd", o.simd, "cpu matcher kernels: auto, avx2, sse2, neon or scalar")
      ->capture_default_str();
  cmd->add_option("--alpha", o.alpha,
                  "rectification free scaling 0..1: 0 keeps only pixels that see the scene, 1 "
                  "keeps every raw pixel")
      ->capture_default_str();
  cmd->add_option(
      "--png", o.png_dir,
      "write each pair's rectified left image and colour-mapped disparity as PNG into this folder");
  cmd->add_option("--json", o.json_path,
                  "write the run's report (counts, stage medians, latency, CPU, density)");
  auto* rate = cmd->add_option("--rate", o.rate_hz,
                               "replay a recording at this rate [Hz] (default: its own rate)")
                   ->check(CLI::PositiveNumber);
  auto* fast = cmd->add_flag("--as-fast-as-possible", o.as_fast_as_possible,
                             "replay a recording as fast as the daemon takes the pairs");
  rate->excludes(fast);
  cmd->add_option("--depth-every", o.depth_every, "publish depth for every Nth pair")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--domain", o.domain_id, "DDS domain id (the board's)")
      ->capture_default_str()
      ->check(CLI::Range(0, 229));
  cmd->add_flag(
      "--loopback", o.loopback,
      "loopback-only Cyclone config (127.0.0.1, unicast discovery); otherwise CYCLONEDDS_URI or "
      "Cyclone's defaults apply");
  cmd->add_option(
         "--wait-for-reader", o.wait_for_reader_s,
         "before the first pair, wait up to this many seconds for a reader of left_rect and "
         "disparity "
         "(a replay for one consumer; best-effort samples sent before it is discovered are lost)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-pairs", o.max_pairs,
                  "stop after this many pairs from the source (0: until it ends)")
      ->capture_default_str();
  cmd->add_option("--progress-every", o.progress_period_s,
                  "seconds between progress lines on stderr (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  return cmd;
}

}  // namespace navbox::stereo
