// The vehicle file: the shipped boards/vehicles/thesis-quadrotor.toml is
// exactly FlightControlOptions{} (every field compared, and every key of the
// file shown to land in the field of its name), hostile vehicle files are
// refused with their file:line:column messages, and navbox-board-check
// reports a board whose vehicle file is missing or bad.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <toml++/toml.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "board_test_util.hpp"  // tests/unit/board: TempProject, BoardText
#include "rt_core/control/vehicle_file.hpp"

namespace navbox::control {
namespace {

namespace fs = std::filesystem;
using board::BoardError;
using board::test::BoardText;
using board::test::dump;
using board::test::has_error;
using board::test::has_error_at;
using board::test::quoted;
using board::test::TempProject;

// A field added to an option struct must be added to the vehicle file, its
// reader (rt_core/control/vehicle_file.cpp), boards/README.md and fields() below.
static_assert(sizeof(VehicleParameters) == 2 * 8);
static_assert(sizeof(PositionControllerGains) == 15 * 8);  // 14 numbers and observer_enabled
static_assert(sizeof(FlightMode) == 7 * 8);
static_assert(sizeof(FlightModeTable) == kFlightModeCount * sizeof(FlightMode));
static_assert(sizeof(LowLevelStateMachineOptions) == 1 * 8);
static_assert(sizeof(FusionMonitorOptions) == 8 * 8);  // 7 numbers and innovation_window
static_assert(sizeof(AlphaBetaGains) == 2 * 8);
static_assert(sizeof(EmergencyDescentOptions) == 19 * 8);
static_assert(sizeof(FlightControlOptions) == 16 + 120 + 168 + 8 + 64 + 152 + 7 * 8);
static_assert(sizeof(WatchdogTimeouts) == 4 * 8);

const fs::path kShipped = fs::path(NAVBOX_VEHICLES_DIR) / "thesis-quadrotor.toml";

/// Every value of a vehicle, named by its path in the file ("position_controller.kp_per_s2").
std::vector<std::pair<std::string, double>> fields(const VehicleFile& v) {
  const FlightControlOptions& o = v.flight;
  std::vector<std::pair<std::string, double>> f = {
      {"vehicle.span_m", v.span_m},
      {"vehicle.mass_kg", o.vehicle.mass_kg},
      {"vehicle.max_thrust_n", o.vehicle.max_thrust_n},
      {"position_controller.kp_per_s2", o.gains.kp_per_s2},
      {"position_controller.kd_per_s", o.gains.kd_per_s},
      {"position_controller.disturbance_time_constant_s", o.gains.disturbance_time_constant_s},
      {"position_controller.observer_enabled", o.gains.observer_enabled ? 1.0 : 0.0},
      {"position_controller.max_disturbance_n", o.gains.max_disturbance_n},
      {"position_controller.max_tilt_rad", o.gains.max_tilt_rad},
      {"position_controller.min_thrust_fraction", o.gains.min_thrust_fraction},
      {"position_controller.max_thrust_fraction", o.gains.max_thrust_fraction},
      {"position_controller.max_accel_horizontal_mps2", o.gains.max_accel_horizontal_mps2},
      {"position_controller.max_accel_vertical_mps2", o.gains.max_accel_vertical_mps2},
      {"position_controller.max_position_error_m", o.gains.max_position_error_m},
      {"position_controller.attitude_integrator_gain_per_s",
       o.gains.attitude_integrator_gain_per_s},
      {"position_controller.max_attitude_integral_rad", o.gains.max_attitude_integral_rad},
      {"position_controller.yaw_gain_per_s", o.gains.yaw_gain_per_s},
      {"position_controller.max_yaw_rate_radps", o.gains.max_yaw_rate_radps},
      {"state_machine.moved_threshold_m", o.machine.moved_threshold_m},
      {"fusion_monitor.max_sigma_p_m", o.monitor.max_sigma_p_m},
      {"fusion_monitor.max_sigma_v_mps", o.monitor.max_sigma_v_mps},
      {"fusion_monitor.max_filter_silence_s", o.monitor.max_filter_silence_s},
      {"fusion_monitor.max_imu_silence_s", o.monitor.max_imu_silence_s},
      {"fusion_monitor.innovation_window", double(o.monitor.innovation_window)},
      {"fusion_monitor.max_rejected_fraction", o.monitor.max_rejected_fraction},
      {"fusion_monitor.odometry_timeout_s", o.monitor.odometry_timeout_s},
      {"fusion_monitor.max_quaternion_norm_error", o.monitor.max_quaternion_norm_error},
      {"emergency_descent.alpha", o.descent.gains.alpha},
      {"emergency_descent.beta", o.descent.gains.beta},
      {"emergency_descent.descent_speed_mps", o.descent.descent_speed_mps},
      {"emergency_descent.near_ground_speed_mps", o.descent.near_ground_speed_mps},
      {"emergency_descent.slow_below_m", o.descent.slow_below_m},
      {"emergency_descent.ground_altitude_m", o.descent.ground_altitude_m},
      {"emergency_descent.ramp_s", o.descent.ramp_s},
      {"emergency_descent.k_fraction_per_mps", o.descent.k_fraction_per_mps},
      {"emergency_descent.ki_fraction_per_m", o.descent.ki_fraction_per_m},
      {"emergency_descent.max_trim_fraction", o.descent.max_trim_fraction},
      {"emergency_descent.min_thrust_ratio", o.descent.min_thrust_ratio},
      {"emergency_descent.max_thrust_ratio", o.descent.max_thrust_ratio},
      {"emergency_descent.still_window_s", o.descent.still_window_s},
      {"emergency_descent.still_speed_mps", o.descent.still_speed_mps},
      {"emergency_descent.hover_tolerance", o.descent.hover_tolerance},
      {"emergency_descent.thrust_low_margin", o.descent.thrust_low_margin},
      {"emergency_descent.touchdown_dwell_s", o.descent.touchdown_dwell_s},
      {"emergency_descent.altitude_timeout_s", o.descent.altitude_timeout_s},
      {"emergency_descent.nominal_hover_fraction", o.descent.nominal_hover_fraction},
      {"takeoff_landing.takeoff_height_m", o.takeoff_height_m},
      {"takeoff_landing.landing_speed_mps", o.landing_speed_mps},
      {"takeoff_landing.landing_depth_m", o.landing_depth_m},
      {"takeoff_landing.touchdown_height_m", o.touchdown_height_m},
      {"takeoff_landing.touchdown_press_m", o.touchdown_press_m},
      {"takeoff_landing.touchdown_speed_mps", o.touchdown_speed_mps},
      {"takeoff_landing.touchdown_dwell_s", o.touchdown_dwell_s},
      {"watchdog.imu_timeout_s", v.watchdog.imu_timeout_s},
      {"watchdog.filter_timeout_s", v.watchdog.filter_timeout_s},
      {"watchdog.companion_timeout_s", v.watchdog.companion_timeout_s},
      {"watchdog.companion_startup_s", v.watchdog.companion_startup_s},
  };
  const char* const modes[] = {"fast", "careful", "accurate"};
  for (std::size_t i = 0; i < kFlightModeCount; ++i) {
    const FlightMode& m = o.modes.modes[i];
    const std::string s = std::string("flight_modes.") + modes[i] + ".";
    f.insert(f.end(), {{s + "max_speed_mps", m.max_speed_mps},
                       {s + "max_vertical_speed_mps", m.max_vertical_speed_mps},
                       {s + "max_yaw_rate_radps", m.max_yaw_rate_radps},
                       {s + "bandwidth_radps", m.bandwidth_radps},
                       {s + "tracking_radius_m", m.tracking_radius_m},
                       {s + "waypoint_radius_m", m.waypoint_radius_m},
                       {s + "dwell_s", m.dwell_s}});
  }
  return f;
}

/// The compiled-in defaults as a VehicleFile (span_m: the thesis' 0.77 m).
VehicleFile defaults() {
  VehicleFile v;
  v.span_m = 0.77;
  return v;
}

VehicleFile load_ok(const fs::path& file) {
  auto result = load_vehicle(file);
  if (auto* errors = std::get_if<std::vector<BoardError>>(&result)) {
    ADD_FAILURE() << file << ":\n" << dump(*errors);
    return {};
  }
  return std::get<VehicleFile>(std::move(result));
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The shipped file with its header lines' comments cut, for BoardText's line edits.
BoardText shipped_text() {
  std::istringstream in(read_text(kShipped));
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.starts_with("[")) line = line.substr(0, line.find(']') + 1);
    text += line + "\n";
  }
  return BoardText(text);
}

class VehicleErrors : public ::testing::Test {
 protected:
  /// Writes text as <dir>/<name>.toml and loads it; its errors.
  std::vector<BoardError> load(const BoardText& text,
                               const std::string& name = "thesis-quadrotor") {
    return load_raw(text.str(), name);
  }
  std::vector<BoardError> load_raw(const std::string& text,
                                   const std::string& name = "thesis-quadrotor") {
    const std::string relative = "boards/vehicles/" + name + ".toml";
    project_.write_file(relative, text);
    file_ = project_.root() / relative;
    auto result = load_vehicle(file_);
    if (auto* e = std::get_if<std::vector<BoardError>>(&result)) return *e;
    return {};
  }
  TempProject project_;
  BoardText t_ = shipped_text();
  fs::path file_;
};

#define EXPECT_ERROR(errors, line, text)                               \
  EXPECT_TRUE(has_error(errors, line, text))                           \
      << "expected at line " << (line) << ": " << (text) << "\ngot:\n" \
      << dump(errors)

TEST(VehicleFile, ShippedFileIsExactlyTheCompiledInDefaults) {
  const VehicleFile v = load_ok(kShipped);
  EXPECT_EQ(v.name, "thesis-quadrotor");
  EXPECT_EQ(v.description, "Pelican-class quadrotor with the navigation box (Paper 3 §5.4)");
  EXPECT_EQ(v.file, kShipped);
  const auto got = fields(v);
  const auto want = fields(defaults());
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].second, want[i].second) << got[i].first;  // exact, not near
  }
  EXPECT_EQ(v.flight.vehicle.hover_fraction(), FlightControlOptions{}.vehicle.hover_fraction());
  EXPECT_EQ(summary(v), "vehicle 'thesis-quadrotor' (" + kShipped.string() +
                            "): 0.77 m, 1.70 kg, max thrust 33.4 N");
}

/// Each number key of the shipped file, changed alone, changes exactly the field of its
/// name: no key is read into another field, no field of fields() is missing a key, and
/// fields() compares every key (a field left out of fields() fails here).
TEST(VehicleFile, EveryKeyLandsInTheFieldOfItsName) {
  const toml::table shipped = toml::parse_file(kShipped.string());
  std::vector<std::string> keys;
  const auto collect = [&](auto&& self, const toml::table& t, const std::string& prefix) -> void {
    for (const auto& [k, node] : t) {
      const std::string path = prefix + std::string(k.str());
      if (const auto* sub = node.as_table()) {
        self(self, *sub, path + ".");
      } else if (!node.is_string()) {
        keys.push_back(path);
      }
    }
  };
  collect(collect, shipped, "");
  const auto want = fields(defaults());
  EXPECT_EQ(keys.size(), want.size()) << "the file's number keys and the compared fields";

  TempProject project;
  const fs::path file = project.root() / "thesis-quadrotor.toml";
  for (const std::string& key : keys) {
    toml::table changed = shipped;
    toml::node* node = changed.at_path(key).node();
    ASSERT_NE(node, nullptr) << key;
    if (auto* f = node->as_floating_point()) {
      *f = f->get() == 0.0 ? 0.01 : f->get() * 1.01;
    } else if (auto* i = node->as_integer()) {
      *i = i->get() + 1;
    } else if (auto* b = node->as_boolean()) {
      *b = !b->get();
    } else {
      ADD_FAILURE() << key << " is neither a number nor a boolean";
      continue;
    }
    {
      std::ofstream out(file);
      out << changed << "\n";
    }
    const auto got = fields(load_ok(file));
    ASSERT_EQ(got.size(), want.size());
    std::vector<std::string> differing;
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (got[i].second != want[i].second) differing.push_back(got[i].first);
    }
    EXPECT_EQ(differing, std::vector<std::string>{key}) << "changing " << key;
  }
}

TEST_F(VehicleErrors, TomlSyntaxErrorNamesLineAndColumn) {
  const int line = t_.set("vehicle", "mass_kg", "1.7 kg");
  const auto e = load(t_);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_EQ(e[0].line, line);
  EXPECT_GT(e[0].column, 0);
  EXPECT_EQ(e[0].file, file_.string());
}

TEST_F(VehicleErrors, UnknownKeyWithDidYouMeanAndTheMissingKey) {
  const int line = t_.add("position_controller", "kp_per_s = 6.25");
  t_.remove("position_controller", "kp_per_s2");
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "unknown key 'kp_per_s' in [position_controller] (did you mean 'kp_per_s2'?)");
  EXPECT_ERROR(e, t_.section("position_controller"),
               "missing key 'kp_per_s2' in [position_controller]");
  EXPECT_EQ(e.size(), 2u) << dump(e);
  bool formatted = false;
  for (const auto& error : e) {
    formatted |= board::format(error) ==
                 file_.string() + ":" + std::to_string(line) +
                     ":1: unknown key 'kp_per_s' in [position_controller] (did you mean "
                     "'kp_per_s2'?)";
  }
  EXPECT_TRUE(formatted) << dump(e);
}

TEST_F(VehicleErrors, ValueOfTheWrongType) {
  const int mass = t_.set("vehicle", "mass_kg", quoted("1.7kg"));
  const int observer = t_.set("position_controller", "observer_enabled", quoted("yes"));
  const int window = t_.set("fusion_monitor", "innovation_window", "10.5");
  const int speed = t_.set("flight_modes.fast", "max_speed_mps", "[1.5]");
  const auto e = load(t_);
  EXPECT_TRUE(has_error_at(e, mass, 11,
                           "'mass_kg = \"1.7kg\"' in [vehicle]: expected a decimal number in kg, "
                           "got a string; units belong in the key name, write the plain number"))
      << dump(e);
  EXPECT_ERROR(e, observer,
               "'observer_enabled = \"yes\"' in [position_controller]: expected true or false, "
               "got a string (a boolean has no quotes)");
  EXPECT_ERROR(e, window,
               "'innovation_window = 10.5' in [fusion_monitor]: expected an integer, got a float");
  EXPECT_ERROR(e, speed,
               "'max_speed_mps = [1.5]' in [flight_modes.fast]: expected a decimal number in m/s, "
               "got an array");
  EXPECT_EQ(e.size(), 4u) << dump(e);
}

TEST_F(VehicleErrors, ValuesOutOfTheirRange) {
  const int kp = t_.set("position_controller", "kp_per_s2", "-1");
  const int tilt = t_.set("position_controller", "max_tilt_rad", "1.6");
  const int window = t_.set("fusion_monitor", "innovation_window", "65");
  const int dwell = t_.set("flight_modes.accurate", "dwell_s", "-0.5");
  const int nan = t_.set("vehicle", "mass_kg", "nan");
  const auto e = load(t_);
  EXPECT_ERROR(e, kp, "'kp_per_s2 = -1' in [position_controller] is out of range (0, 1000] 1/s^2");
  EXPECT_ERROR(e, tilt,
               "'max_tilt_rad = 1.6' in [position_controller] is out of range (0, "
               "1.57079632679) radians");
  EXPECT_ERROR(e, window, "'innovation_window = 65' in [fusion_monitor] is out of range 1..64");
  EXPECT_ERROR(e, dwell,
               "'dwell_s = -0.5' in [flight_modes.accurate] is out of range [0, 3600] seconds");
  EXPECT_ERROR(e, nan, "'mass_kg = nan' in [vehicle]: expected a decimal number in kg, got nan");
  EXPECT_EQ(e.size(), 5u) << dump(e);
}

TEST_F(VehicleErrors, MissingKeysAndSections) {
  t_.remove("flight_modes.accurate", "dwell_s");
  t_.remove_section("state_machine");
  t_.remove_section("flight_modes.careful");
  const int accurate = t_.section("flight_modes.accurate");
  const auto e = load(t_);
  EXPECT_ERROR(e, accurate, "missing key 'dwell_s' in [flight_modes.accurate]");
  EXPECT_ERROR(e, 0, "missing section [state_machine]: a vehicle file holds every section");
  EXPECT_ERROR(e, t_.section("flight_modes.fast"),
               "missing section [flight_modes.careful]: every flight mode needs its values");
  EXPECT_EQ(e.size(), 3u) << dump(e);
}

TEST_F(VehicleErrors, UnknownSectionsAndFlightModesWithDidYouMean) {
  t_.append("[fusion_monitr]");
  const int monitor = t_.line_count();
  t_.append("[flight_modes.carefull]");
  const int mode = t_.line_count();
  t_.append("[autopilot]");
  const int autopilot = t_.line_count();
  const auto e = load(t_);
  EXPECT_ERROR(e, monitor, "unknown section [fusion_monitr] (did you mean 'fusion_monitor'?)");
  EXPECT_ERROR(e, mode,
               "unknown flight mode [flight_modes.carefull] (did you mean 'careful'?): the modes "
               "are fast, careful and accurate");
  EXPECT_ERROR(e, autopilot, "unknown section [autopilot]");
}

TEST_F(VehicleErrors, KeysOutsideSectionsAndSectionsWrittenAsKeys) {
  t_.remove_section("state_machine");
  const std::string text = "mass_kg = 1.7\nstate_machine = 3\n" + t_.str();
  const auto e = load_raw(text);
  EXPECT_ERROR(e, 1, "key 'mass_kg' outside any section: start with [vehicle]");
  EXPECT_ERROR(e, 2, "'state_machine' is a section: write [state_machine] and its keys");
}

TEST_F(VehicleErrors, NameMustMatchTheFileName) {
  const int line = t_.key("vehicle", "name");
  EXPECT_ERROR(load(t_, "other"), line,
               "name 'thesis-quadrotor' does not match the file name 'other.toml': a vehicle is "
               "named by its file (other.toml)");
}

TEST_F(VehicleErrors, RulesBetweenKeys) {
  const int min = t_.set("position_controller", "min_thrust_fraction", "0.95");
  auto e = load(t_);
  EXPECT_ERROR(e, min,
               "'min_thrust_fraction' in [position_controller] must be below 'max_thrust_fraction' "
               "(0.95 >= 0.9)");

  t_ = shipped_text();
  const int thrust = t_.set("vehicle", "mass_kg", "3.2");
  e = load(t_);
  EXPECT_ERROR(e, thrust + 1,
               "'max_thrust_n' in [vehicle] cannot hover the vehicle: mass_kg x g needs "
               "0.941176470588 of it, at or above [position_controller] max_thrust_fraction = 0.9");

  t_ = shipped_text();
  t_.set("emergency_descent", "alpha", "1.9");
  const int beta = t_.set("emergency_descent", "beta", "0.5");
  e = load(t_);
  EXPECT_ERROR(e, beta, "are outside the alpha-beta filter's stability triangle");
}

TEST_F(VehicleErrors, MissingFileAndNotAFile) {
  auto result = load_vehicle(project_.root() / "boards/vehicles/none.toml");
  auto* e = std::get_if<std::vector<BoardError>>(&result);
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->size(), 1u);
  EXPECT_EQ(board::format((*e)[0]),
            (project_.root() / "boards/vehicles/none.toml").string() +
                ": no such file: a board's [board] vehicle names a vehicle file relative to the "
                "board folder (boards/vehicles/<name>.toml, see boards/README.md)");
  result = load_vehicle(project_.root() / "boards");
  e = std::get_if<std::vector<BoardError>>(&result);
  ASSERT_NE(e, nullptr);
  EXPECT_ERROR(*e, 0, "is not a regular file");
}

/// Runs navbox-board-check on args; its exit status and its stdout and stderr.
std::pair<int, std::string> board_check(const std::string& args) {
  const std::string command = std::string(NAVBOX_BOARD_CHECK) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[512];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

TEST(VehicleBoardCheck, ReportsABoardWhoseVehicleFileIsMissing) {
  TempProject p;
  BoardText board;
  const int line = board.set("board", "vehicle", quoted("../vehicles/gone.toml"));
  const fs::path dir = p.write_board("t", board.str());
  const auto [status, output] = board_check(dir.string());
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find((dir / "board.toml").string() + ":" + std::to_string(line) +
                        ":11: vehicle file '../vehicles/gone.toml' ("),
            std::string::npos)
      << output;
  EXPECT_NE(output.find(") does not exist"), std::string::npos) << output;
}

TEST(VehicleBoardCheck, ReportsTheErrorsOfTheVehicleFileABoardNames) {
  TempProject p;
  BoardText vehicle = shipped_text();
  const int line = vehicle.set("takeoff_landing", "takeoff_height_m", "-1");
  p.write_file("boards/vehicles/thesis-quadrotor.toml", vehicle.str());
  fs::remove(p.root() / "boards/vehicles/test.toml");  // the vehicle file the test board names
  BoardText board;
  board.set("board", "vehicle", quoted("../vehicles/thesis-quadrotor.toml"));
  const fs::path dir = p.write_board("t", board.str());
  auto [status, output] = board_check(dir.string());
  EXPECT_EQ(status, 2) << output;
  const std::string where = (p.root() / "boards/vehicles/thesis-quadrotor.toml").string() + ":" +
                            std::to_string(line) + ":20: ";
  EXPECT_NE(output.find(where + "'takeoff_height_m = -1' in [takeoff_landing] is out of range (0, "
                                "1000] metres"),
            std::string::npos)
      << output;

  // The shipped vehicle passes, and is printed with the board.
  p.write_file("boards/vehicles/thesis-quadrotor.toml", read_text(kShipped));
  std::tie(status, output) = board_check(dir.string());
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("vehicle 'thesis-quadrotor' ("), std::string::npos) << output;
  // A vehicle file alone, and a folder of them.
  std::tie(status, output) = board_check((p.root() / "boards/vehicles").string());
  EXPECT_EQ(status, 0) << output;
  std::tie(status, output) = board_check(kShipped.string());
  EXPECT_EQ(status, 0) << output;
}

}  // namespace
}  // namespace navbox::control
