// load_board(): board.toml -> BoardConfig, every section (TOML table) read by
// its own function with SectionReader, then the consistency rules
// (board_rules.cpp).
#include "hal/board/board_reader.hpp"

#include <algorithm>
#include <array>
#include <span>

#include "hal/board/board_file.hpp"
#include "hal/board/board_rules.hpp"
#include "hal/board/did_you_mean.hpp"
#include "hal/board/section_reader.hpp"
#include "hal/board/toml_node.hpp"

namespace navbox::board {
namespace {

constexpr Word<Role> kRoles[] = {{"rt", Role::kRt}, {"companion", Role::kCompanion}};
constexpr Word<Arch> kArches[] = {
    {"x86_64", Arch::kX86_64}, {"armhf", Arch::kArmhf}, {"aarch64", Arch::kAarch64}};
constexpr Word<HalPort> kPorts[] = {{"linux", HalPort::kLinux}, {"mock", HalPort::kMock}};
constexpr Word<ImuModel> kModels[] = {{"adis16407", ImuModel::kAdis16407},
                                      {"adis16470", ImuModel::kAdis16470}};
constexpr Word<SampleClock> kClocks[] = {{"internal", SampleClock::kInternal},
                                         {"external", SampleClock::kExternal}};
constexpr Word<TriggerEdge> kEdges[] = {{"rising", TriggerEdge::kRising},
                                        {"falling", TriggerEdge::kFalling},
                                        {"both", TriggerEdge::kBoth}};
constexpr Word<FilterScalar> kScalars[] = {{"double", FilterScalar::kDouble},
                                           {"float", FilterScalar::kFloat}};
constexpr Word<int> kImuDrivers[] = {{"adis164xx", 0}};
constexpr Word<int> kCanDrivers[] = {{"autopilot_can", 0}};

constexpr std::array<std::string_view, 7> kPlainSections = {
    "board", "imu", "trigger", "can", "dds", "filter", "camera"};
constexpr std::array<std::string_view, 5> kThreadNames = {"imu", "trigger", "filter", "control",
                                                          "link"};
constexpr std::array<std::string_view, 4> kDaemonNames = {"stereo", "vo", "mapper", "mission"};

/// Stores a value read by the reader and marks the key as parsed.
template <typename T, typename V>
void store(T& field, const std::optional<V>& value, ParsedKeys& parsed, const SectionReader& r,
           std::string_view key) {
  if (!value) return;
  field = static_cast<T>(*value);
  parsed.add(r.name(), key);
}

/// GPIO chip + line, or "none" (data-ready).
void read_data_ready(SectionReader& r, ImuConfig& imu, ParsedKeys& parsed, ErrorSink& errors) {
  const auto chip = r.text("data_ready_gpio_chip", Need::kRequired);
  if (!chip) {
    r.known("data_ready_gpio_line");
    return;
  }
  parsed.add(r.name(), "data_ready_gpio_chip");
  if (*chip == "none") {
    if (r.has("data_ready_gpio_line")) {
      errors.add(r.where("data_ready_gpio_line"),
                 "'data_ready_gpio_line' in [imu] needs a data_ready_gpio_chip (it is \"none\"): "
                 "remove the line or name the chip");
    }
    r.known("data_ready_gpio_line");
    return;
  }
  const auto line = r.integer("data_ready_gpio_line", Need::kRequired, 0, 1023);
  if (line) {
    imu.data_ready = GpioLineRef{*chip, static_cast<unsigned>(*line)};
    parsed.add(r.name(), "data_ready_gpio_line");
  }
}

class Reader {
 public:
  Reader(BoardConfig& config, ParsedKeys& parsed, ErrorSink& errors)
      : c_(config), parsed_(parsed), errors_(errors) {}

  void board(SectionReader& r) {
    store(c_.name, r.text("name", Need::kRequired), parsed_, r, "name");
    store(c_.description, r.text("description", Need::kRequired), parsed_, r, "description");
    store(c_.role, r.word<Role>("role", Need::kRequired, kRoles), parsed_, r, "role");
    store(c_.arch, r.word<Arch>("arch", Need::kRequired, kArches), parsed_, r, "arch");
    store(c_.toolchain, r.text("toolchain", Need::kRequired), parsed_, r, "toolchain");
    store(c_.cpu_count, r.integer("cpu_count", Need::kRequired, 1, 1024), parsed_, r, "cpu_count");
    if (const auto cpus = r.integer_list("isolated_cpus", Need::kOptional, 0, 1023)) {
      c_.isolated_cpus.assign(cpus->begin(), cpus->end());
      parsed_.add(r.name(), "isolated_cpus");
    }
    store(c_.hal_port, r.word<HalPort>("hal_port", Need::kRequired, kPorts), parsed_, r,
          "hal_port");
    // The vehicle an RT board flies; a companion flies none.
    const bool role_known = parsed_.ok("board", "role");
    if (role_known && c_.role == Role::kCompanion) {
      r.known("vehicle");
      if (r.has("vehicle")) {
        errors_.add(r.where("vehicle"),
                    "'vehicle' in [board] is not used on a companion board (role = companion): "
                    "remove it or set role = rt");
      }
      return;
    }
    store(c_.vehicle, r.text("vehicle", role_known ? Need::kRequired : Need::kOptional), parsed_,
          r, "vehicle");
  }

  void imu(SectionReader& r) {
    ImuConfig& imu = c_.imu.emplace();
    if (r.word<int>("driver", Need::kRequired, kImuDrivers)) {
      imu.driver = "adis164xx";
      parsed_.add(r.name(), "driver");
    }
    store(imu.model, r.word<ImuModel>("model", Need::kRequired, kModels), parsed_, r, "model");
    store(imu.spi_device, r.text("spi_device", Need::kRequired), parsed_, r, "spi_device");
    store(imu.spi_mode, r.integer("spi_mode", Need::kRequired, 0, 3), parsed_, r, "spi_mode");
    store(imu.spi_speed_hz, r.integer("spi_speed_hz", Need::kRequired, 1, 100'000'000), parsed_, r,
          "spi_speed_hz");
    store(imu.sample_clock, r.word<SampleClock>("sample_clock", Need::kRequired, kClocks), parsed_,
          r, "sample_clock");
    store(imu.sample_rate_hz, r.number("sample_rate_hz", Need::kRequired), parsed_, r,
          "sample_rate_hz");
    read_data_ready(r, imu, parsed_, errors_);
    store(imu.thread, r.text("thread", Need::kRequired), parsed_, r, "thread");
  }

  void trigger(SectionReader& r) {
    TriggerConfig& t = c_.trigger.emplace();
    store(t.gpio_chip, r.text("gpio_chip", Need::kRequired), parsed_, r, "gpio_chip");
    if (const auto lines = r.integer_list("gpio_lines", Need::kRequired, 0, 1023)) {
      if (lines->empty() || lines->size() > 4) {
        errors_.add(r.where("gpio_lines"),
                    "'gpio_lines' in [trigger] must list 1 to 4 lines (one per camera "
                    "trigger), got " +
                        std::to_string(lines->size()));
      } else {
        for (const auto l : *lines) t.gpio_lines.push_back(static_cast<unsigned>(l));
        parsed_.add(r.name(), "gpio_lines");
      }
    }
    store(t.edge, r.word<TriggerEdge>("edge", Need::kRequired, kEdges), parsed_, r, "edge");
    store(t.camera_rate_hz, r.number("camera_rate_hz", Need::kRequired), parsed_, r,
          "camera_rate_hz");
    store(t.debounce_us, r.integer("debounce_us", Need::kRequired, 0, 1'000'000), parsed_, r,
          "debounce_us");
    store(t.thread, r.text("thread", Need::kRequired), parsed_, r, "thread");
  }

  void can(SectionReader& r) {
    CanConfig& can = c_.can.emplace();
    store(can.interface, r.text("interface", Need::kRequired), parsed_, r, "interface");
    store(can.bitrate_bps, r.integer("bitrate_bps", Need::kRequired, 1, 1'000'000), parsed_, r,
          "bitrate_bps");
    if (r.word<int>("driver", Need::kRequired, kCanDrivers)) {
      can.driver = "autopilot_can";
      parsed_.add(r.name(), "driver");
    }
    store(can.thread, r.text("thread", Need::kRequired), parsed_, r, "thread");
  }

  void dds(SectionReader& r) {
    // Cyclone DDS maps a domain to UDP ports 7400 + 250 * domain + ...: 232 is the last that fits.
    store(c_.dds.domain_id, r.integer("domain_id", Need::kRequired, 0, 232), parsed_, r,
          "domain_id");
    store(c_.dds.interface, r.text("interface", Need::kRequired), parsed_, r, "interface");
    if (const auto peers = r.text_list("peers", Need::kRequired)) {
      c_.dds.peers = *peers;
      parsed_.add(r.name(), "peers");
    }
    // A companion's daemons each talk DDS themselves; an RT board has one link thread.
    const bool rt = !parsed_.ok("board", "role") || c_.role == Role::kRt;
    store(c_.dds.thread, r.text("thread", rt ? Need::kRequired : Need::kOptional), parsed_, r,
          "thread");
  }

  void filter(SectionReader& r) {
    FilterConfig& f = c_.filter.emplace();
    store(f.scalar, r.word<FilterScalar>("scalar", Need::kRequired, kScalars), parsed_, r,
          "scalar");
    store(f.max_clones, r.integer("max_clones", Need::kRequired, 1, 64), parsed_, r, "max_clones");
    store(f.max_keyframes, r.integer("max_keyframes", Need::kRequired, 1, 16), parsed_, r,
          "max_keyframes");
    store(f.odometry_max_delay_s, r.number("odometry_max_delay_s", Need::kRequired), parsed_, r,
          "odometry_max_delay_s");
    store(f.max_updates_per_cycle, r.integer("max_updates_per_cycle", Need::kRequired, 1, 64),
          parsed_, r, "max_updates_per_cycle");
    store(f.baro_sigma_m, r.number("baro_sigma_m", Need::kOptional), parsed_, r, "baro_sigma_m");
    store(f.thread, r.text("thread", Need::kRequired), parsed_, r, "thread");
  }

  void camera(SectionReader& r) {
    CameraConfig& cam = c_.camera.emplace();
    if (const auto p = r.numbers("p_body_cam_m", Need::kRequired, 3)) {
      std::copy(p->begin(), p->end(), cam.p_body_cam_m.begin());
      parsed_.add(r.name(), "p_body_cam_m");
    }
    if (const auto q = r.numbers("q_body_cam_wxyz", Need::kRequired, 4)) {
      std::copy(q->begin(), q->end(), cam.q_body_cam_wxyz.begin());
      parsed_.add(r.name(), "q_body_cam_wxyz");
    }
  }

  void thread(SectionReader& r, std::string_view thread_name) {
    ThreadConfig& t = c_.threads.emplace_back();
    t.name = std::string(thread_name);
    store(t.priority, r.integer("priority", Need::kRequired, -1000, 1000), parsed_, r, "priority");
    store(t.cpu, r.cpu("cpu", Need::kRequired), parsed_, r, "cpu");
    store(t.stack_bytes, r.integer("stack_bytes", Need::kRequired, 0, std::int64_t{1} << 40),
          parsed_, r, "stack_bytes");
    store(t.period_s, r.number("period_s", Need::kOptional), parsed_, r, "period_s");
  }

  void daemon(SectionReader& r, std::string_view daemon_name) {
    DaemonConfig& d = c_.daemons.emplace_back();
    d.name = std::string(daemon_name);
    store(d.cpu, r.cpu("cpu", Need::kRequired), parsed_, r, "cpu");
    store(d.nice, r.integer("nice", Need::kOptional, -20, 19), parsed_, r, "nice");
  }

 private:
  BoardConfig& c_;
  ParsedKeys& parsed_;
  ErrorSink& errors_;
};

std::vector<std::string_view> known_section_names() {
  std::vector<std::string_view> names(kPlainSections.begin(), kPlainSections.end());
  static const auto kThreadSections = [] {
    std::array<std::string, kThreadNames.size() + kDaemonNames.size()> s;
    std::size_t i = 0;
    for (const auto n : kThreadNames) s[i++] = "thread." + std::string(n);
    for (const auto n : kDaemonNames) s[i++] = "daemon." + std::string(n);
    return s;
  }();
  for (const std::string& s : kThreadSections) names.push_back(s);
  return names;
}

bool is_one_of(std::string_view name, std::span<const std::string_view> names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// Reads one plain section ([board], [imu], ...) with its reader function.
void read_plain_section(Reader& reader, SectionReader& r) {
  const std::string_view n = r.name();
  if (n == "board") {
    reader.board(r);
  } else if (n == "imu") {
    reader.imu(r);
  } else if (n == "trigger") {
    reader.trigger(r);
  } else if (n == "can") {
    reader.can(r);
  } else if (n == "dds") {
    reader.dds(r);
  } else if (n == "filter") {
    reader.filter(r);
  } else if (n == "camera") {
    reader.camera(r);
  }
}

/// The tables of [kind.<name>] sections in file order (a TOML table keeps its keys sorted).
std::vector<std::pair<std::string, const toml::table*>> named_tables(const toml::table& kind_table,
                                                                     std::string_view kind,
                                                                     ErrorSink& errors) {
  std::vector<std::pair<std::string, const toml::table*>> tables;
  for (const auto& [key, node] : kind_table) {
    if (const auto* table = node.as_table()) {
      tables.emplace_back(std::string(key.str()), table);
      continue;
    }
    errors.add(position_of(key.source()),
               "'" + std::string(key.str()) + "' in [" + std::string(kind) + "] is not a " +
                   std::string(kind) + ": its keys belong in a [" + std::string(kind) +
                   ".<name>] section (e.g. [" + std::string(kind) + "." +
                   (kind == "thread" ? "imu" : "vo") + "])");
  }
  std::stable_sort(tables.begin(), tables.end(), [](const auto& a, const auto& b) {
    return a.second->source().begin < b.second->source().begin;
  });
  return tables;
}

/// Reads every section of the file; reports values that are not sections and unknown sections.
void read_sections(const toml::table& root, Reader& reader, BoardConfig& config,
                   ErrorSink& errors) {
  const std::vector<std::string_view> section_names = known_section_names();
  const auto read = [&](const std::string& name, const toml::table& table, auto&& read_fn) {
    SectionReader r(name, table, errors, config.source);
    read_fn(r);
    r.finish();
  };
  // [board] first: the role decides what the other sections need.
  for (const std::string_view name : kPlainSections) {
    if (const auto* table = root.get_as<toml::table>(name)) {
      read(std::string(name), *table, [&](SectionReader& r) { read_plain_section(reader, r); });
    }
  }
  if (const auto* threads = root.get_as<toml::table>("thread")) {
    for (const auto& [name, table] : named_tables(*threads, "thread", errors)) {
      read("thread." + name, *table, [&](SectionReader& r) { reader.thread(r, name); });
    }
  }
  if (const auto* daemons = root.get_as<toml::table>("daemon")) {
    for (const auto& [name, table] : named_tables(*daemons, "daemon", errors)) {
      const std::string section = "daemon." + name;
      if (!is_one_of(name, kDaemonNames)) {
        errors.add(position_of(table->source()),
                   "unknown section [" + section + "]" + did_you_mean(section, section_names));
        continue;
      }
      read(section, *table, [&](SectionReader& r) { reader.daemon(r, name); });
    }
  }
  for (const auto& [key, node] : root) {
    const std::string_view name = key.str();
    const bool known = is_one_of(name, kPlainSections) || name == "thread" || name == "daemon";
    if (node.is_table() && known) continue;
    if (node.is_table()) {
      errors.add(position_of(node.source()),
                 "unknown section [" + std::string(name) + "]" + did_you_mean(name, section_names));
    } else if (known) {
      errors.add(position_of(key.source()),
                 "'" + std::string(name) + "' is a section: write [" + std::string(name) +
                     "] and its keys on the lines below it");
    } else {
      errors.add(position_of(key.source()),
                 "key '" + std::string(name) + "' outside any section: start with [board]");
    }
  }
}

/// Which sections a role needs and which it must not have.
void check_sections_for_role(const toml::table& root, const BoardConfig& config,
                             const ParsedKeys& parsed, ErrorSink& errors) {
  if (!root.contains("dds")) errors.add(0, "missing section [dds]: every board talks DDS");
  if (!root.contains("board")) {
    errors.add(0,
               "missing section [board] (name, description, role, arch, toolchain, cpu_count, "
               "hal_port; vehicle on an rt board)");
    return;
  }
  if (!parsed.ok("board", "role")) return;
  for (const std::string_view name : {"imu", "trigger", "can", "filter", "camera"}) {
    const toml::node* section = root.get(name);
    if (config.role == Role::kRt && !section) {
      errors.add(0, "missing section [" + std::string(name) + "]: a role = rt board needs it");
    } else if (config.role == Role::kCompanion && section) {
      errors.add(position_of(section->source()),
                 "[" + std::string(name) +
                     "] is not used on a companion board (role = companion): remove it or set "
                     "role = rt");
    }
  }
}

/// Resolves [board] vehicle against the board folder; it must name an existing file.
void check_vehicle_file(const std::filesystem::path& folder, BoardConfig& config,
                        ErrorSink& errors) {
  const SourcePosition at = config.source.position("board", "vehicle");
  if (config.vehicle.empty() || std::filesystem::path(config.vehicle).is_absolute()) {
    errors.add(at, "'vehicle = \"" + config.vehicle +
                       "\"' in [board]: name the vehicle file relative to the board folder "
                       "(\"../vehicles/<name>.toml\")");
    return;
  }
  config.vehicle_file = (folder / config.vehicle).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::exists(config.vehicle_file, ec)) {
    errors.add(at, "vehicle file '" + config.vehicle + "' (" + config.vehicle_file.string() +
                       ") does not exist: the path is relative to the board folder; the "
                       "shipped vehicles are in boards/vehicles/ (boards/README.md)");
  } else if (!std::filesystem::is_regular_file(config.vehicle_file, ec)) {
    errors.add(at, "vehicle file '" + config.vehicle + "' (" + config.vehicle_file.string() +
                       ") is not a regular file");
  }
}

}  // namespace

std::variant<BoardConfig, std::vector<BoardError>> load_board(const std::filesystem::path& dir) {
  std::filesystem::path folder = dir;
  if (folder.has_filename() == false && folder.has_parent_path())
    folder = folder.parent_path();  // "boards/x/"
  const std::filesystem::path file = folder / kBoardFileName;
  ErrorSink errors(file.string());
  const std::optional<toml::table> root = parse_board_file(file, errors);
  if (!root) return errors.take();

  BoardConfig config;
  config.file = file;
  ParsedKeys parsed;
  Reader reader(config, parsed, errors);
  read_sections(*root, reader, config, errors);
  check_sections_for_role(*root, config, parsed, errors);

  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(folder, ec).lexically_normal();
  if (!absolute.has_filename()) absolute = absolute.parent_path();  // "." -> "/.../boards/x/"
  if (parsed.ok("board", "name") && config.name != absolute.filename().string()) {
    errors.add(config.source.position("board", "name"),
               "name '" + config.name + "' does not match the board folder '" +
                   absolute.filename().string() + "': a board is named by its folder");
  }
  const std::filesystem::path project_root = absolute.parent_path().parent_path();
  if (parsed.ok("board", "toolchain") && config.toolchain != "host") {
    config.toolchain_file = (project_root / config.toolchain).lexically_normal();
  }
  if (parsed.ok("board", "vehicle")) check_vehicle_file(folder, config, errors);
  check_board_rules(config, parsed, project_root, errors);

  if (!errors.empty()) {
    std::vector<BoardError> found = errors.take();
    std::stable_sort(found.begin(), found.end(),
                     [](const BoardError& a, const BoardError& b) {
                       return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
    return found;
  }
  return config;
}

}  // namespace navbox::board
