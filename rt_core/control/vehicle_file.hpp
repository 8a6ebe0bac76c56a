// A vehicle file (boards/vehicles/<name>.toml, format: boards/README.md):
// every tunable of the flight control (FlightControlOptions) with its unit in
// the key name, in one section per component. Read with the board file's
// machinery (hal/board: toml++, SectionReader, did-you-mean, file:line:column
// messages) and validated like a board file: unknown sections and keys,
// wrong types, ranges, missing keys. Start-up code: it allocates and reads a
// file, and runs before any RT thread.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "hal/board/board_error.hpp"
#include "rt_core/control/flight_control.hpp"

namespace navbox::control {

/// The RT process's watchdog ([watchdog]): how long each source may stay
/// silent before the watchdog reports it.
struct WatchdogTimeouts {
  double imu_timeout_s = 0.020;        ///< between two IMU samples
  double filter_timeout_s = 0.100;     ///< between two filter cycles
  double companion_timeout_s = 1.0;    ///< between two companion messages
  double companion_startup_s = 5.0;    ///< before the first companion message
};

struct VehicleFile {
  std::filesystem::path file;  ///< the file it was read from
  std::string name;            ///< the file's name without .toml
  std::string description;
  double span_m = 0.0;  ///< tip to tip; for the operator and clearances, not used by the controller
  FlightControlOptions flight{};
  WatchdogTimeouts watchdog{};
};

/// Reads and validates a vehicle file; the vehicle, or every error found (a
/// TOML syntax error stops the reading).
[[nodiscard]] std::variant<VehicleFile, std::vector<board::BoardError>> load_vehicle(
    const std::filesystem::path& file);

/// "vehicle 'thesis-quadrotor' (boards/vehicles/thesis-quadrotor.toml): 0.77 m, 1.7 kg"
[[nodiscard]] std::string summary(const VehicleFile& v);

}  // namespace navbox::control
