// OBJ scenes: clear errors for what cannot be loaded; the shipped scenes load
// and agree with the missions flown in them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/mission/mission.hpp"
#include <opencv2/imgcodecs.hpp>

#include "sim/render/obj_scene_loader.hpp"

namespace navbox::sim {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("navbox_scene_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  /// The message of the SceneLoadError that loading `obj` throws ("" if none).
  static std::string error_of(const fs::path& obj) {
    try {
      (void)load_obj_scene(obj);
    } catch (const SceneLoadError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

constexpr const char* kQuad =
    "mtllib q.mtl\no quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "usemtl grey\nf 1/1 2/2 3/3 4/4\n";

TEST_F(SceneFiles, MissingFile) {
  const std::string e = error_of(dir_ / "nothing.obj");
  EXPECT_NE(e.find("nothing.obj"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
}

TEST_F(SceneFiles, MissingTexture) {
  write("q.mtl", "newmtl grey\nKd 1 1 1\nmap_Kd textures/absent.png\n");
  const std::string e = error_of(write("q.obj", kQuad));
  EXPECT_NE(e.find("absent.png"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
}

TEST_F(SceneFiles, UnreadableTexture) {
  write("bad.png", "this is not a PNG");
  write("q.mtl", "newmtl grey\nKd 1 1 1\nmap_Kd bad.png\n");
  const std::string e = error_of(write("q.obj", kQuad));
  EXPECT_NE(e.find("cannot be read"), std::string::npos) << e;
}

TEST_F(SceneFiles, MissingMaterialFile) {
  const std::string e = error_of(write("q.obj", kQuad));  // q.mtl not written
  EXPECT_NE(e.find("q.obj"), std::string::npos) << e;
  EXPECT_FALSE(e.empty());
}

TEST_F(SceneFiles, FaceIndexOutOfRange) {
  write("q.mtl", "newmtl grey\nKd 0.5 0.5 0.5\n");
  const std::string e = error_of(write("q.obj", "mtllib q.mtl\no quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl grey\nf 1 2 9\n"));
  EXPECT_FALSE(e.empty());
  EXPECT_NE(e.find("q.obj"), std::string::npos) << e;
}

TEST_F(SceneFiles, TexturedFaceWithoutTextureCoordinates) {
  cv::Mat white(4, 4, CV_8UC1, cv::Scalar(255));
  ASSERT_TRUE(cv::imwrite((dir_ / "w.png").string(), white));
  write("q.mtl", "newmtl grey\nKd 1 1 1\nmap_Kd w.png\n");
  const std::string e = error_of(write("q.obj", "mtllib q.mtl\no quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl grey\nf 1 2 3\n"));
  EXPECT_NE(e.find("no texture coordinates"), std::string::npos) << e;
}

TEST_F(SceneFiles, NoTriangles) {
  const std::string e = error_of(write("empty.obj", "# nothing\nv 0 0 0\n"));
  EXPECT_NE(e.find("no triangles"), std::string::npos) << e;
}

TEST_F(SceneFiles, AValidQuadLoadsWithItsTextureAndFlippedV) {
  cv::Mat tex(2, 2, CV_8UC1, cv::Scalar(10));
  ASSERT_TRUE(cv::imwrite((dir_ / "t.png").string(), tex));
  write("q.mtl", "newmtl grey\nKd 0.5 0.5 0.5\nmap_Kd t.png\n");
  const SceneMesh m = load_obj_scene(write("q.obj", kQuad));
  EXPECT_EQ(m.triangle_count(), 2u);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].albedo.rows, 2);
  EXPECT_FLOAT_EQ(m.materials[0].albedo_scale, 0.5F);
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].name, "quad");
  EXPECT_FLOAT_EQ(m.vertices[0].uv[1], 1.0F);  // vt 0 0: the texture's bottom row
}

// --- the shipped scenes -----------------------------------------------------

const SceneObject* find_object(const SceneMesh& m, const std::string& name) {
  for (const SceneObject& o : m.objects) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

/// Smallest clearance of the vehicle to the scene's objects (but the named
/// mission obstacles) along a mission's paths, sampled every 5 cm.
double path_clearance_m(const SceneMesh& scene, const Mission& mission, const std::string& skip_prefix) {
  ObstacleCourse course;
  for (const SceneObject& o : scene.objects) {
    if (!skip_prefix.empty() && o.name.rfind(skip_prefix, 0) == 0) continue;
    course.add({o.bounds_nav_m.min(), o.bounds_nav_m.max()});
  }
  double worst = 1e9;
  for (const MissionAction& a : mission.script) {
    if (a.kind != MissionAction::Kind::kPath) continue;
    Eigen::Vector3d from(0.0, 0.0, a.path.front().p_nav_m.z());  // from the take-off point at the path's height
    for (const control::Waypoint& w : a.path) {
      for (double s = 0.0; s <= 1.0; s += 0.05 / std::max(0.05, (w.p_nav_m - from).norm())) {
        worst = std::min(worst, course.clearance_m(from + s * (w.p_nav_m - from), VehicleEnvelope{}));
      }
      from = w.p_nav_m;
    }
  }
  return worst;
}

TEST(ShippedScenes, LoadWithAboutSixHundredTexturedTriangles) {
  for (const char* name : {"room", "room_poor_texture", "corridor_window", "corridor_window_poor_texture"}) {
    const SceneMesh m = load_obj_scene(fs::path(NAVBOX_SCENES_DIR) / (std::string(name) + ".obj"));
    EXPECT_GT(m.triangle_count(), 400u) << name;
    EXPECT_LT(m.triangle_count(), 1000u) << name;
    for (const SceneMaterial& mat : m.materials) {
      EXPECT_FALSE(mat.texture_path.empty()) << name << " " << mat.name;
      EXPECT_GE(mat.albedo.rows, 256) << name << " " << mat.name;
    }
  }
}

TEST(ShippedScenes, CorridorHoldsExactlyTheWindowMissionsObstacles) {
  const SceneMesh m = load_obj_scene(fs::path(NAVBOX_SCENES_DIR) / "corridor_window.obj");
  const ObstacleCourse course = make_mission("window", 1.0).obstacles;
  ASSERT_EQ(course.boxes().size(), 6u);
  for (std::size_t k = 0; k < course.boxes().size(); ++k) {
    const SceneObject* o = find_object(m, "obstacle_" + std::to_string(k));
    ASSERT_NE(o, nullptr) << "obstacle_" << k;
    EXPECT_TRUE(o->bounds_nav_m.min().isApprox(course.boxes()[k].min_m, 1e-4)) << k << ": " << o->bounds_nav_m.min().transpose();
    EXPECT_TRUE(o->bounds_nav_m.max().isApprox(course.boxes()[k].max_m, 1e-4)) << k << ": " << o->bounds_nav_m.max().transpose();
  }
  // Everything else (hall, clutter) stays out of the vehicle's way.
  EXPECT_GT(path_clearance_m(m, make_mission("window", 1.0), "obstacle_"), 0.5);
}

TEST(ShippedScenes, RoomKeepsClearOfTheSquareAndFailsafeMissions) {
  const SceneMesh m = load_obj_scene(fs::path(NAVBOX_SCENES_DIR) / "room.obj");
  for (const char* mission : {"square", "failsafe", "failsafe-fusion"}) {
    EXPECT_GT(path_clearance_m(m, make_mission(mission, 1.0), ""), 0.5) << mission;
  }
}

}  // namespace
}  // namespace navbox::sim
