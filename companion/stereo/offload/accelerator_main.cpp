// navbox-stereo-accel: the stereo matcher in the FPGA card's place. The
// stereo daemon's offload backend creates a shared-memory region and starts
// this program with its name; it builds its matcher for the size the region
// names, reports ready, and matches each pair the host submits into the
// region's slots. It exits on SIGTERM/SIGINT, when the host closes the region
// and when the host process goes away (it then removes the region's name).
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>

#include "companion/stereo/offload/accelerator_loop.hpp"
#include "companion/stereo/offload/offload_region.hpp"
#include "companion/stereo/offload/shared_memory_mapping.hpp"

namespace {

using namespace navbox::stereo::offload;

volatile std::sig_atomic_t stop_requested = 0;

extern "C" void request_stop(int /*signal_number*/) { stop_requested = 1; }

void install_stop_handler() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a stop interrupts the wait for the next pair
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

/// Blocks SIGTERM/SIGINT on this thread (and the threads it starts) or unblocks them.
void block_stop_signals(bool block) {
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(block ? SIG_BLOCK : SIG_UNBLOCK, &stop_signals, nullptr);
}

void report_ready(RegionHeader& header, AcceleratorState state, const std::string& error) {
  std::strncpy(header.accelerator_error, error.c_str(), sizeof header.accelerator_error - 1);
  header.accelerator_pid.store(static_cast<std::int32_t>(getpid()));
  header.accelerator_state.store(state, std::memory_order_release);
  sem_post(&header.accelerator_ready);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "navbox-stereo-accel: the stereo matcher in the FPGA card's place. Attaches to the stereo "
      "daemon's "
      "shared-memory region, matches each rectified pair the daemon submits into one of its two "
      "slots "
      "(census 9x7, Hamming cost, 8-path aggregation, winner-takes-all, left-right check; the "
      "daemon runs the "
      "small-segment filter) and exits when the daemon closes the region or goes away, or on "
      "SIGTERM. "
      "Started by the daemon's offload backend, not by hand."};
  std::string region_name;
  std::int64_t host_check_ms = 100;
  app.add_option("--region", region_name,
                 "name of the POSIX shared-memory region (shm_open), e.g. /navbox-stereo-1")
      ->required();
  app.add_option("--host-check-ms", host_check_ms,
                 "how often to look for the host while idle, in ms")
      ->check(CLI::Range(1, 10'000))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  install_stop_handler();
  std::optional<SharedMemoryMapping> mapping;
  try {
    mapping.emplace(SharedMemoryMapping::attach(region_name));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "navbox-stereo-accel: %s\n", error.what());
    return 2;
  }
  if (const std::string error = check_region(mapping->data(), mapping->bytes()); !error.empty()) {
    std::fprintf(stderr, "navbox-stereo-accel: %s\n", error.c_str());
    return 2;  // the header may not be ours: nothing written into it
  }
  auto& region = *std::launder(static_cast<OffloadRegion*>(mapping->data()));

  std::unique_ptr<AcceleratorLoop> loop;
  block_stop_signals(
      true);  // the matcher's worker threads inherit the mask: stops reach this thread
  try {
    loop = std::make_unique<AcceleratorLoop>(region, stop_requested);
  } catch (const std::exception& error) {
    report_ready(region.header, AcceleratorState::kFailed, error.what());
    std::fprintf(stderr, "navbox-stereo-accel: %s\n", error.what());
    return 2;
  }
  block_stop_signals(false);
  report_ready(region.header, AcceleratorState::kReady, "");

  const LoopEnd end = loop->run(host_check_ms);
  if (end == LoopEnd::kHostGone) mapping->unlink_name();  // nobody else will
  return 0;
}
