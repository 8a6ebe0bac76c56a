// The shipped scenes, in N (z up, the take-off point at the origin):
// - room: the room of the "square" and "failsafe" missions (a 2 m square at
//   1 m and 1.5 m, yaw 0): 7 m × 7 m × 3 m around it, boxes and pillars in
//   its corners, every surface at least 1 m from the vehicle's path.
// - corridor_window: the "window" mission's obstacle course (its boxes,
//   objects obstacle_0 … obstacle_5, from ObstacleCourse), in a hall with a
//   floor, a ceiling and clutter before the corridor and beyond it.
// Each comes textured and poorly textured (nearly uniform surfaces: the
// visual odometry's failure case).
#pragma once

#include "sim/mission/obstacle_course.hpp"
#include "sim/scenes/generator/obj_writer.hpp"

namespace navbox::sim {

enum class SceneTexturing { kTextured, kPoor };

[[nodiscard]] ObjWriter room_scene(SceneTexturing texturing);
[[nodiscard]] ObjWriter corridor_window_scene(const ObstacleCourse& window_course, SceneTexturing texturing);

}  // namespace navbox::sim
