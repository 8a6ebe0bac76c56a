// navbox-scene-gen: writes the shipped scenes (sim/scenes: room, the window
// mission's corridor, and their poorly textured variants) and their noise
// textures. The corridor's obstacles come from the window mission itself.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "sim/mission/mission.hpp"
#include "sim/scenes/generator/noise_texture.hpp"
#include "sim/scenes/generator/scene_layouts.hpp"

namespace {

using navbox::sim::NoiseTextureRecipe;

void write_texture(const std::filesystem::path& folder, const char* file, const NoiseTextureRecipe& recipe) {
  const std::filesystem::path path = folder / file;
  if (!cv::imwrite(path.string(), navbox::sim::make_noise_texture(recipe))) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"navbox-scene-gen: writes the simulator's shipped OBJ scenes and their noise textures"};
  std::string out = ".";
  app.add_option("--out", out, "folder to write into (sim/scenes of the repository)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::filesystem::path folder(out);
    std::filesystem::create_directories(folder / "textures");
    const std::filesystem::path t = folder / "textures";
    write_texture(t, "concrete.png", {.base_period_px = 128, .octaves = 6, .persistence = 0.65, .blobs = 60,
                                      .blob_radius_px = 10.0, .mean_dn = 120.0, .contrast_dn = 38.0, .seed = 11});
    write_texture(t, "plaster.png", {.base_period_px = 64, .octaves = 5, .persistence = 0.7, .blobs = 30,
                                     .blob_radius_px = 22.0, .mean_dn = 150.0, .contrast_dn = 36.0, .seed = 12});
    write_texture(t, "ceiling.png", {.base_period_px = 128, .octaves = 6, .persistence = 0.6, .blobs = 20,
                                     .blob_radius_px = 30.0, .mean_dn = 170.0, .contrast_dn = 30.0, .seed = 13});
    write_texture(t, "crate.png", {.base_period_px = 64, .octaves = 5, .persistence = 0.75, .blobs = 50,
                                   .blob_radius_px = 14.0, .mean_dn = 110.0, .contrast_dn = 45.0, .seed = 14});
    write_texture(t, "stone.png", {.base_period_px = 32, .octaves = 4, .persistence = 0.7, .blobs = 80,
                                   .blob_radius_px = 8.0, .mean_dn = 100.0, .contrast_dn = 40.0, .seed = 15});
    write_texture(t, "speckle.png", {.base_period_px = 16, .octaves = 3, .persistence = 0.8, .blobs = 120,
                                     .blob_radius_px = 6.0, .mean_dn = 128.0, .contrast_dn = 55.0, .seed = 16});
    // Poorly textured: one slow gradient-like octave, barely above the noise floor.
    write_texture(t, "low_texture.png", {.base_period_px = 256, .octaves = 1, .persistence = 0.5, .blobs = 0,
                                         .blob_radius_px = 1.0, .mean_dn = 140.0, .contrast_dn = 3.0, .seed = 17});

    const std::string header = "# Written by navbox-scene-gen (sim/scenes/generator). Positions in N (z up) [m].\n";
    using navbox::sim::SceneTexturing;
    const navbox::sim::ObstacleCourse course = navbox::sim::make_mission("window", 1.0).obstacles;
    const struct {
      const char* stem;
      navbox::sim::ObjWriter scene;
    } scenes[] = {{"room", navbox::sim::room_scene(SceneTexturing::kTextured)},
                  {"room_poor_texture", navbox::sim::room_scene(SceneTexturing::kPoor)},
                  {"corridor_window", navbox::sim::corridor_window_scene(course, SceneTexturing::kTextured)},
                  {"corridor_window_poor_texture", navbox::sim::corridor_window_scene(course, SceneTexturing::kPoor)}};
    for (const auto& s : scenes) {
      s.scene.write(folder, s.stem, header);
      std::printf("%s.obj: %zu triangles\n", s.stem, s.scene.triangle_count());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "navbox-scene-gen: %s\n", e.what());
    return 1;
  }
  return 0;
}
