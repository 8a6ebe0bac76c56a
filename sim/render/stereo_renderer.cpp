#include "sim/render/stereo_renderer.hpp"

#include <stdexcept>
#include <string>

#include "sim/render/gl_api.hpp"

namespace navbox::sim {

namespace {

bool clip_control_available() {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major > 4 || (major == 4 && minor >= 5)) return true;
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e != nullptr && std::string(e) == "GL_ARB_clip_control") return true;
  }
  return false;
}

DepthView depth_view_of(const StereoCameraRig& rig, const StereoRendererOptions& o) {
  return o.depth_view ? *o.depth_view : undistorted_left_depth_view(rig.left);
}

Eigen::Matrix4f clip_from_nav(const Eigen::Matrix4d& clip_from_cam, const Eigen::Isometry3d& T_nav_cam) {
  return (clip_from_cam * T_nav_cam.inverse().matrix()).cast<float>();
}

void check_size(const GreyImage& image, const CameraModel& camera, const char* name) {
  if (image.width_px != camera.width_px || image.height_px != camera.height_px ||
      image.pixels.size() != static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px)) {
    throw std::invalid_argument(std::string("StereoRenderer::render: the ") + name +
                                " image is not the camera's size (use make_frame())");
  }
}

}  // namespace

StereoRenderer::StereoRenderer(const StereoCameraRig& rig, const SceneMesh& scene, const StereoRendererOptions& options)
    : rig_(rig),
      options_(options),
      depth_view_(depth_view_of(rig, options)),
      layout_(make_stereo_render_layout(rig, depth_view_, options.render_scale)),
      framebuffer_(layout_.framebuffer_width_px, layout_.framebuffer_height_px),
      mesh_(scene, options.max_anisotropy),
      left_remap_(rig.left, layout_.left_render, layout_.framebuffer_width_px, 0),
      right_remap_(rig.right, layout_.right_render, layout_.framebuffer_width_px, layout_.right_x_px()),
      depth_resampling_(depth_view_, layout_.left_render, layout_.left_render.width_px,
                        static_cast<float>(options.near_m)),
      sensor_(options.sensor, options.noise_seed),
      render_grey_(static_cast<std::size_t>(layout_.framebuffer_width_px) *
                   static_cast<std::size_t>(layout_.framebuffer_height_px)),
      render_sum_(render_grey_.size()),
      window_depth_(static_cast<std::size_t>(layout_.left_render.width_px) *
                    static_cast<std::size_t>(layout_.left_render.height_px)) {
  if (!(options.near_m > 0.0)) throw std::invalid_argument("StereoRenderer: near_m must be positive");
  const bool zero_to_one = clip_control_available();
  if (zero_to_one) glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  clip_from_left_ = clip_from_camera(layout_.left_render, options.near_m, zero_to_one);
  clip_from_right_ = clip_from_camera(layout_.right_render, options.near_m, zero_to_one);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // reversed depth: nearer is larger, 0 is nothing
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glClearColor(0.0F, 0.0F, 0.0F, 0.0F);
  glClearDepth(0.0);
  throw_on_gl_error("renderer set-up");
  // One draw and read-back now, so the driver compiles its shader variants
  // here and not in the first render().
  draw(Eigen::Isometry3d::Identity());
  framebuffer_.read_colour(0, 0, layout_.framebuffer_width_px, layout_.framebuffer_height_px, render_grey_.data());
  framebuffer_.read_depth(0, 0, layout_.left_render.width_px, layout_.left_render.height_px, window_depth_.data());
  throw_on_gl_error("first draw");
}

StereoFrame StereoRenderer::make_frame() const {
  StereoFrame f;
  f.left = {.width_px = rig_.left.width_px, .height_px = rig_.left.height_px,
            .pixels = std::vector<std::uint8_t>(static_cast<std::size_t>(rig_.left.width_px * rig_.left.height_px))};
  f.right = {.width_px = rig_.right.width_px, .height_px = rig_.right.height_px,
             .pixels = std::vector<std::uint8_t>(static_cast<std::size_t>(rig_.right.width_px * rig_.right.height_px))};
  const PinholeView& d = depth_view_.view;
  f.depth_left_m = {.width_px = d.width_px, .height_px = d.height_px,
                    .z_m = std::vector<float>(static_cast<std::size_t>(d.width_px * d.height_px))};
  return f;
}

void StereoRenderer::draw(const Eigen::Isometry3d& T_nav_cam_left) const {
  framebuffer_.bind();
  glViewport(0, 0, layout_.framebuffer_width_px, layout_.framebuffer_height_px);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  shader_.use();
  glViewport(0, 0, layout_.left_render.width_px, layout_.left_render.height_px);
  shader_.set_clip_from_nav(clip_from_nav(clip_from_left_, T_nav_cam_left));
  mesh_.draw(shader_);
  glViewport(layout_.right_x_px(), 0, layout_.right_render.width_px, layout_.right_render.height_px);
  shader_.set_clip_from_nav(clip_from_nav(clip_from_right_, T_nav_cam_left * rig_.T_left_right));
  mesh_.draw(shader_);
}

void StereoRenderer::render(const CameraMotion& motion, const ExposureSettings& exposure, std::uint64_t seq,
                            StereoFrame& out) {
  check_size(out.left, rig_.left, "left");
  check_size(out.right, rig_.right, "right");
  if (out.depth_left_m.z_m.size() != static_cast<std::size_t>(depth_view_.view.width_px) *
                                         static_cast<std::size_t>(depth_view_.view.height_px)) {
    throw std::invalid_argument("StereoRenderer::render: the depth image is not the depth view's size (use make_frame())");
  }
  if (motion.sub_exposures < 1 || motion.sub_exposures > 255) {
    throw std::invalid_argument("StereoRenderer::render: sub_exposures must be 1…255");
  }
  const int w = layout_.framebuffer_width_px, h = layout_.framebuffer_height_px;
  const auto n = static_cast<unsigned>(motion.sub_exposures);
  for (unsigned s = 0; s < n; ++s) {
    draw(motion.at(static_cast<double>(s) / n));
    if (s == 0) {
      framebuffer_.read_depth(0, 0, layout_.left_render.width_px, layout_.left_render.height_px, window_depth_.data());
    }
    framebuffer_.read_colour(0, 0, w, h, render_grey_.data());
    if (n == 1) break;
    if (s == 0) {
      for (std::size_t i = 0; i < render_grey_.size(); ++i) render_sum_[i] = render_grey_[i];
    } else {
      for (std::size_t i = 0; i < render_grey_.size(); ++i) render_sum_[i] = static_cast<std::uint16_t>(render_sum_[i] + render_grey_[i]);
    }
  }
  if (n > 1) {
    for (std::size_t i = 0; i < render_grey_.size(); ++i) {
      render_grey_[i] = static_cast<std::uint8_t>((render_sum_[i] + n / 2) / n);
    }
  }
  left_remap_.apply(render_grey_.data(), out.left.pixels.data());
  right_remap_.apply(render_grey_.data(), out.right.pixels.data());
  sensor_.expose(out.left.pixels.data(), out.left.pixels.data(), out.left.pixels.size(), exposure, seq, 0);
  sensor_.expose(out.right.pixels.data(), out.right.pixels.data(), out.right.pixels.size(), exposure, seq, 1);
  depth_resampling_.apply(window_depth_.data(), out.depth_left_m.z_m.data());
  out.seq = seq;
}

std::string StereoRenderer::renderer_description() const {
  return context_.renderer_description() + ", anisotropy " + std::to_string(static_cast<int>(mesh_.anisotropy()));
}

}  // namespace navbox::sim
