// load_vehicle(): <name>.toml -> VehicleFile, one table of keys per section
// read with the board file's SectionReader, then the rules between keys.
#include "rt_core/control/vehicle_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <span>
#include <string_view>

#include "hal/board/board_file.hpp"
#include "hal/board/did_you_mean.hpp"
#include "hal/board/section_reader.hpp"
#include "hal/board/toml_node.hpp"

namespace navbox::control {
namespace {

using board::ErrorSink;
using board::Need;
using board::Range;
using board::SectionReader;

/// A number key of a section whose values land in an S.
template <typename S>
struct Key {
  std::string_view key;
  double S::*field;
  Range range;
};

constexpr Range positive(double max) { return {0.0, max, true, false}; }
constexpr Range non_negative(double max) { return {0.0, max, false, false}; }

constexpr Key<VehicleParameters> kVehicleKeys[] = {
    {"mass_kg", &VehicleParameters::mass_kg, positive(1000.0)},
    {"max_thrust_n", &VehicleParameters::max_thrust_n, positive(100'000.0)},
};

using Gains = PositionControllerGains;
constexpr Key<Gains> kGainKeys[] = {
    {"kp_per_s2", &Gains::kp_per_s2, positive(1000.0)},
    {"kd_per_s", &Gains::kd_per_s, positive(1000.0)},
    {"disturbance_time_constant_s", &Gains::disturbance_time_constant_s, positive(1000.0)},
    {"max_disturbance_n", &Gains::max_disturbance_n, non_negative(100'000.0)},
    {"max_tilt_rad", &Gains::max_tilt_rad, {0.0, 1.5707963267948966, true, true}},
    {"min_thrust_fraction", &Gains::min_thrust_fraction, {0.0, 1.0, false, true}},
    {"max_thrust_fraction", &Gains::max_thrust_fraction, positive(1.0)},
    {"max_accel_horizontal_mps2", &Gains::max_accel_horizontal_mps2, positive(100.0)},
    {"max_accel_vertical_mps2", &Gains::max_accel_vertical_mps2, positive(100.0)},
    {"max_position_error_m", &Gains::max_position_error_m, positive(1000.0)},
    {"attitude_integrator_gain_per_s", &Gains::attitude_integrator_gain_per_s,
     non_negative(1000.0)},
    {"max_attitude_integral_rad", &Gains::max_attitude_integral_rad, non_negative(1.5)},
    {"yaw_gain_per_s", &Gains::yaw_gain_per_s, non_negative(1000.0)},
    {"max_yaw_rate_radps", &Gains::max_yaw_rate_radps, positive(100.0)},
};

constexpr Key<FlightMode> kModeKeys[] = {
    {"max_speed_mps", &FlightMode::max_speed_mps, positive(100.0)},
    {"max_vertical_speed_mps", &FlightMode::max_vertical_speed_mps, positive(100.0)},
    {"max_yaw_rate_radps", &FlightMode::max_yaw_rate_radps, positive(100.0)},
    {"bandwidth_radps", &FlightMode::bandwidth_radps, positive(1000.0)},
    {"tracking_radius_m", &FlightMode::tracking_radius_m, positive(1000.0)},
    {"waypoint_radius_m", &FlightMode::waypoint_radius_m, positive(1000.0)},
    {"dwell_s", &FlightMode::dwell_s, non_negative(3600.0)},
};
/// [flight_modes.<name>], in FlightModeId order.
constexpr std::array<std::string_view, kFlightModeCount> kModeNames = {"fast", "careful",
                                                                       "accurate"};

constexpr Key<LowLevelStateMachineOptions> kMachineKeys[] = {
    {"moved_threshold_m", &LowLevelStateMachineOptions::moved_threshold_m, positive(1000.0)},
};

using Monitor = FusionMonitorOptions;
constexpr Key<Monitor> kMonitorKeys[] = {
    {"max_sigma_p_m", &Monitor::max_sigma_p_m, positive(1e6)},
    {"max_sigma_v_mps", &Monitor::max_sigma_v_mps, positive(1e6)},
    {"max_filter_silence_s", &Monitor::max_filter_silence_s, positive(60.0)},
    {"max_imu_silence_s", &Monitor::max_imu_silence_s, positive(60.0)},
    {"max_rejected_fraction", &Monitor::max_rejected_fraction, positive(1.0)},
    {"odometry_timeout_s", &Monitor::odometry_timeout_s, positive(3600.0)},
    {"max_quaternion_norm_error", &Monitor::max_quaternion_norm_error, positive(0.5)},
};

using Descent = EmergencyDescentOptions;
constexpr Key<Descent> kDescentKeys[] = {
    {"descent_speed_mps", &Descent::descent_speed_mps, positive(100.0)},
    {"near_ground_speed_mps", &Descent::near_ground_speed_mps, positive(100.0)},
    {"slow_below_m", &Descent::slow_below_m, non_negative(10'000.0)},
    {"ground_altitude_m", &Descent::ground_altitude_m, {-10'000.0, 10'000.0, false, false}},
    {"ramp_s", &Descent::ramp_s, non_negative(3600.0)},
    {"k_fraction_per_mps", &Descent::k_fraction_per_mps, positive(10.0)},
    {"ki_fraction_per_m", &Descent::ki_fraction_per_m, non_negative(10.0)},
    {"max_trim_fraction", &Descent::max_trim_fraction, non_negative(1.0)},
    {"min_thrust_ratio", &Descent::min_thrust_ratio, positive(1.0)},
    {"max_thrust_ratio", &Descent::max_thrust_ratio, {1.0, 100.0, false, false}},
    {"still_window_s", &Descent::still_window_s, positive(3600.0)},
    {"still_speed_mps", &Descent::still_speed_mps, positive(100.0)},
    {"hover_tolerance", &Descent::hover_tolerance, {0.0, 1.0, false, true}},
    {"thrust_low_margin", &Descent::thrust_low_margin, {0.0, 1.0, false, true}},
    {"touchdown_dwell_s", &Descent::touchdown_dwell_s, positive(3600.0)},
    {"altitude_timeout_s", &Descent::altitude_timeout_s, positive(3600.0)},
    {"nominal_hover_fraction", &Descent::nominal_hover_fraction, {0.0, 1.0, true, true}},
};

constexpr Key<WatchdogTimeouts> kWatchdogKeys[] = {
    {"imu_timeout_s", &WatchdogTimeouts::imu_timeout_s, positive(10.0)},
    {"filter_timeout_s", &WatchdogTimeouts::filter_timeout_s, positive(60.0)},
    {"companion_timeout_s", &WatchdogTimeouts::companion_timeout_s, positive(3600.0)},
    {"companion_startup_s", &WatchdogTimeouts::companion_startup_s, non_negative(3600.0)},
};

using Flight = FlightControlOptions;
constexpr Key<Flight> kTakeoffKeys[] = {
    {"takeoff_height_m", &Flight::takeoff_height_m, positive(1000.0)},
    {"landing_speed_mps", &Flight::landing_speed_mps, positive(100.0)},
    {"landing_depth_m", &Flight::landing_depth_m, non_negative(100.0)},
    {"touchdown_height_m", &Flight::touchdown_height_m, positive(100.0)},
    {"touchdown_press_m", &Flight::touchdown_press_m, non_negative(100.0)},
    {"touchdown_speed_mps", &Flight::touchdown_speed_mps, positive(100.0)},
    {"touchdown_dwell_s", &Flight::touchdown_dwell_s, non_negative(3600.0)},
};

constexpr std::array<std::string_view, 8> kSections = {
    "vehicle",        "position_controller", "flight_modes",    "state_machine",
    "fusion_monitor", "emergency_descent",   "takeoff_landing", "watchdog"};

template <typename S>
void read_keys(SectionReader& r, S& into, std::span<const Key<S>> keys) {
  for (const Key<S>& k : keys) {
    if (const auto v = r.number(k.key, Need::kRequired, k.range)) into.*k.field = *v;
  }
}

class Reader {
 public:
  Reader(VehicleFile& v, ErrorSink& errors) : v_(v), errors_(errors) {}

  void vehicle(SectionReader& r) {
    if (const auto name = r.text("name", Need::kRequired)) {
      v_.name = *name;
      const std::string stem = v_.file.stem().string();
      if (*name != stem) {
        errors_.add(r.where("name"), "name '" + *name + "' does not match the file name '" +
                                         v_.file.filename().string() +
                                         "': a vehicle is named by its file (" + stem + ".toml)");
      }
    }
    if (const auto d = r.text("description", Need::kRequired)) v_.description = *d;
    if (const auto s = r.number("span_m", Need::kRequired, positive(100.0))) v_.span_m = *s;
    read_keys<VehicleParameters>(r, v_.flight.vehicle, kVehicleKeys);
  }

  void position_controller(SectionReader& r) {
    read_keys<Gains>(r, v_.flight.gains, kGainKeys);
    if (const auto b = r.boolean("observer_enabled", Need::kRequired)) {
      v_.flight.gains.observer_enabled = *b;
    }
  }

  void flight_mode(SectionReader& r, FlightMode& mode) {
    read_keys<FlightMode>(r, mode, kModeKeys);
  }

  void state_machine(SectionReader& r) {
    read_keys<LowLevelStateMachineOptions>(r, v_.flight.machine, kMachineKeys);
  }

  void fusion_monitor(SectionReader& r) {
    read_keys<Monitor>(r, v_.flight.monitor, kMonitorKeys);
    const auto window = r.integer("innovation_window", Need::kRequired, 1,
                                  std::int64_t(FusionMonitor::kMaxInnovationWindow));
    if (window) v_.flight.monitor.innovation_window = std::size_t(*window);
  }

  void emergency_descent(SectionReader& r) {
    Descent& d = v_.flight.descent;
    const auto alpha = r.number("alpha", Need::kRequired, {0.0, 2.0, true, true});
    const auto beta = r.number("beta", Need::kRequired, {0.0, 4.0, true, true});
    if (alpha) d.gains.alpha = *alpha;
    if (beta) d.gains.beta = *beta;
    if (alpha && beta && !d.gains.valid()) {
      errors_.add(r.where("beta"),
                  "'alpha = " + board::number_text(*alpha) +
                      "', 'beta = " + board::number_text(*beta) +
                      "' in [emergency_descent] are outside the alpha-beta filter's stability "
                      "triangle: 0 < alpha < 2, 0 < beta < 4 - 2 alpha");
    }
    read_keys<Descent>(r, d, kDescentKeys);
  }

  void takeoff_landing(SectionReader& r) { read_keys<Flight>(r, v_.flight, kTakeoffKeys); }

  void watchdog(SectionReader& r) { read_keys<WatchdogTimeouts>(r, v_.watchdog, kWatchdogKeys); }

 private:
  VehicleFile& v_;
  ErrorSink& errors_;
};

/// Rules between keys of different sections, once every key was read.
void check_rules(const toml::table& root, const VehicleFile& v, ErrorSink& errors) {
  const auto at = [&](std::string_view section, std::string_view key) {
    const toml::node* n = root.at_path(std::string(section) + "." + std::string(key)).node();
    return n ? board::position_of(n->source()) : board::SourcePosition{};
  };
  const FlightControlOptions& f = v.flight;
  if (!(f.gains.min_thrust_fraction < f.gains.max_thrust_fraction)) {
    errors.add(at("position_controller", "min_thrust_fraction"),
               "'min_thrust_fraction' in [position_controller] must be below "
               "'max_thrust_fraction' (" +
                   board::number_text(f.gains.min_thrust_fraction) +
                   " >= " + board::number_text(f.gains.max_thrust_fraction) + ")");
  }
  const double hover = f.vehicle.hover_fraction();
  if (!(hover < f.gains.max_thrust_fraction)) {
    errors.add(at("vehicle", "max_thrust_n"),
               "'max_thrust_n' in [vehicle] cannot hover the vehicle: mass_kg x g needs " +
                   board::number_text(hover) +
                   " of it, at or above [position_controller] max_thrust_fraction = " +
                   board::number_text(f.gains.max_thrust_fraction));
  }
}

/// Reads every section; reports missing, unknown and misplaced ones.
void read_sections(const toml::table& root, VehicleFile& v, ErrorSink& errors,
                   board::SourceMap& source) {
  Reader reader(v, errors);
  const std::vector<std::string_view> names(kSections.begin(), kSections.end());
  const auto read = [&](const std::string& name, const toml::table& table, auto&& read_fn) {
    SectionReader r(name, table, errors, source);
    read_fn(r);
    r.finish();
  };
  for (const auto& [key, node] : root) {
    const std::string_view name = key.str();
    const bool known = std::find(names.begin(), names.end(), name) != names.end();
    if (!node.is_table()) {
      errors.add(board::position_of(key.source()),
                 known
                     ? "'" + std::string(name) + "' is a section: write [" + std::string(name) +
                           "] and its keys on the lines below it"
                     : "key '" + std::string(name) + "' outside any section: start with [vehicle]");
    } else if (!known) {
      errors.add(board::position_of(node.source()),
                 "unknown section [" + std::string(name) + "]" + board::did_you_mean(name, names));
    }
  }
  for (const std::string_view name : kSections) {
    const auto* table = root.get_as<toml::table>(name);
    if (!table) {
      if (!root.contains(name)) {
        errors.add(0, "missing section [" + std::string(name) +
                          "]: a vehicle file holds every "
                          "section (boards/vehicles/thesis-quadrotor.toml has them all)");
      }
      continue;
    }
    const std::string section(name);
    if (name == "vehicle") {
      read(section, *table, [&](SectionReader& r) { reader.vehicle(r); });
    } else if (name == "position_controller") {
      read(section, *table, [&](SectionReader& r) { reader.position_controller(r); });
    } else if (name == "state_machine") {
      read(section, *table, [&](SectionReader& r) { reader.state_machine(r); });
    } else if (name == "fusion_monitor") {
      read(section, *table, [&](SectionReader& r) { reader.fusion_monitor(r); });
    } else if (name == "emergency_descent") {
      read(section, *table, [&](SectionReader& r) { reader.emergency_descent(r); });
    } else if (name == "takeoff_landing") {
      read(section, *table, [&](SectionReader& r) { reader.takeoff_landing(r); });
    } else if (name == "watchdog") {
      read(section, *table, [&](SectionReader& r) { reader.watchdog(r); });
    } else {  // flight_modes: one sub-table per mode
      std::vector<std::string_view> modes;
      for (const std::string_view m : kModeNames) modes.push_back(m);
      for (const auto& [key, node] : *table) {
        const std::string_view mode = key.str();
        const std::string sub = "flight_modes." + std::string(mode);
        if (!node.is_table()) {
          errors.add(board::position_of(key.source()),
                     "'" + std::string(mode) +
                         "' in [flight_modes] is not a flight mode: its "
                         "keys belong in a [flight_modes.<mode>] section ([flight_modes.fast], "
                         "[flight_modes.careful], [flight_modes.accurate])");
        } else if (std::find(modes.begin(), modes.end(), mode) == modes.end()) {
          errors.add(board::position_of(node.source()),
                     "unknown flight mode [" + sub + "]" + board::did_you_mean(mode, modes) +
                         ": the modes are fast, careful and accurate");
        }
      }
      for (std::size_t i = 0; i < kModeNames.size(); ++i) {
        const std::string sub = "flight_modes." + std::string(kModeNames[i]);
        const auto* mode_table = table->get_as<toml::table>(kModeNames[i]);
        if (!mode_table) {
          errors.add(board::position_of(table->source()),
                     "missing section [" + sub + "]: every flight mode needs its values");
          continue;
        }
        read(sub, *mode_table,
             [&](SectionReader& r) { reader.flight_mode(r, v.flight.modes.modes[i]); });
      }
    }
  }
}

}  // namespace

std::variant<VehicleFile, std::vector<board::BoardError>> load_vehicle(
    const std::filesystem::path& file) {
  ErrorSink errors(file.string());
  const std::optional<toml::table> root = board::parse_toml_file(
      file, errors,
      "no such file: a board's [board] vehicle names a vehicle file relative to the board folder "
      "(boards/vehicles/<name>.toml, see boards/README.md)",
      "a vehicle file");
  if (!root) return errors.take();

  VehicleFile v;
  v.file = file;
  board::SourceMap source;
  read_sections(*root, v, errors, source);
  if (errors.empty()) check_rules(*root, v, errors);
  if (!errors.empty()) {
    std::vector<board::BoardError> found = errors.take();
    std::stable_sort(found.begin(), found.end(),
                     [](const board::BoardError& a, const board::BoardError& b) {
                       return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
    return found;
  }
  return v;
}

std::string summary(const VehicleFile& v) {
  char figures[96];
  std::snprintf(figures, sizeof figures, "%.2f m, %.2f kg, max thrust %.1f N", v.span_m,
                v.flight.vehicle.mass_kg, v.flight.vehicle.max_thrust_n);
  return "vehicle '" + v.name + "' (" + v.file.string() + "): " + figures;
}

}  // namespace navbox::control
