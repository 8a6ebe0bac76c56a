// Text form of a BoardConfig (see board_print.hpp).
#include "hal/board/board_print.hpp"

#include <algorithm>
#include <sstream>

namespace navbox::board {
namespace {
std::string cpu_text(int cpu) { return cpu < 0 ? "any" : std::to_string(cpu); }
}  // namespace

std::string describe(const BoardConfig& c) {
  std::ostringstream o;
  o.precision(12);
  o << "board " << c.name << " (" << c.file.string() << ")\n"
    << "  " << c.description << "\n"
    << "  role " << to_string(c.role) << ", arch " << to_string(c.arch) << ", toolchain "
    << c.toolchain << ", " << c.cpu_count << " CPU(s), hal_port " << to_string(c.hal_port) << "\n";
  if (!c.isolated_cpus.empty()) {
    o << "  isolated CPUs:";
    for (const int i : c.isolated_cpus) o << ' ' << i;
    o << '\n';
  }
  if (!c.vehicle.empty()) o << "  vehicle: " << c.vehicle_file.string() << "\n";
  if (c.imu) {
    const ImuConfig& i = *c.imu;
    o << "  imu: " << i.driver << " " << to_string(i.model) << " on " << i.spi_device << " (mode "
      << i.spi_mode << ", " << i.spi_speed_hz << " Hz), " << i.sample_rate_hz << " Hz "
      << to_string(i.sample_clock) << " clock, data ready "
      << (i.data_ready ? i.data_ready->chip + " line " + std::to_string(i.data_ready->line)
                       : std::string("none"))
      << ", thread " << i.thread << "\n";
  }
  if (c.trigger) {
    const TriggerConfig& t = *c.trigger;
    o << "  trigger: " << t.gpio_chip << " line(s)";
    for (const unsigned l : t.gpio_lines) o << ' ' << l;
    o << ", " << to_string(t.edge) << " edge, cameras at " << t.camera_rate_hz << " Hz, debounce "
      << t.debounce_us << " us, thread " << t.thread << "\n";
  }
  if (c.can) {
    o << "  can: " << c.can->interface << " at " << c.can->bitrate_bps << " bit/s, driver "
      << c.can->driver << ", thread " << c.can->thread << "\n";
  }
  o << "  dds: domain " << c.dds.domain_id << " on " << c.dds.interface << ", peers ";
  if (c.dds.peers.empty()) o << "none (multicast discovery)";
  for (std::size_t i = 0; i < c.dds.peers.size(); ++i) o << (i ? ", " : "") << c.dds.peers[i];
  o << ", thread "
    << (c.dds.thread.empty() ? std::string("none (each daemon its own participant)") : c.dds.thread)
    << "\n";
  if (c.filter) {
    const FilterConfig& f = *c.filter;
    o << "  filter: " << to_string(f.scalar) << ", " << c.filter_hz() << " Hz, max_clones "
      << f.max_clones << ", max_keyframes " << f.max_keyframes << ", odometry_max_delay "
      << f.odometry_max_delay_s << " s, max_updates_per_cycle " << f.max_updates_per_cycle
      << ", thread " << f.thread << "\n";
  }
  if (c.camera) {
    const auto& p = c.camera->p_body_cam_m;
    const auto& q = c.camera->q_body_cam_wxyz;
    o << "  camera: at (" << p[0] << ", " << p[1] << ", " << p[2] << ") m in the body frame, q_body_cam ("
      << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3] << ")\n";
  }
  std::vector<const ThreadConfig*> threads;
  for (const ThreadConfig& t : c.threads) threads.push_back(&t);
  std::stable_sort(
      threads.begin(), threads.end(),
      [](const ThreadConfig* a, const ThreadConfig* b) { return a->priority > b->priority; });
  for (const ThreadConfig* t : threads) {
    o << "  thread " << t->name << ": "
      << (t->priority > 0 ? "SCHED_FIFO " + std::to_string(t->priority)
                          : std::string("SCHED_OTHER"))
      << ", cpu " << cpu_text(t->cpu) << ", stack " << t->stack_bytes << " bytes, ";
    if (t->period_s > 0.0) {
      o << "period " << t->period_s << " s (" << 1.0 / t->period_s << " Hz)\n";
    } else {
      o << "event-driven\n";
    }
  }
  for (const DaemonConfig& d : c.daemons) {
    o << "  daemon " << d.name << ": cpu " << cpu_text(d.cpu) << ", nice " << d.nice << "\n";
  }
  return o.str();
}

}  // namespace navbox::board
