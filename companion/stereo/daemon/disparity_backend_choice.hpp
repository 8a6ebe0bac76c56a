// The choice of the disparity backend behind the FPGA-host boundary
// (navbox-stereo run --backend): "cpu", the SGM matcher in this process, or
// "offload", the accelerator process fed through shared memory.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "companion/stereo/matcher/disparity_backend.hpp"
#include "companion/stereo/sgm/sgm_options.hpp"

namespace navbox::stereo {

enum class BackendKind { kCpu, kOffload };

[[nodiscard]] std::optional<BackendKind> parse_backend_kind(std::string_view name);

/// The backend for rectified pairs of width x height px (offload: started
/// from accelerator_path, "" for navbox-stereo-accel beside this program);
/// nullptr with the reason and what to do in `error` when it cannot be made.
[[nodiscard]] std::unique_ptr<DisparityBackend> make_disparity_backend(
    BackendKind kind, int width_px, int height_px, int disparities, const SgmOptions& sgm,
    const std::string& accelerator_path, std::string& error);

}  // namespace navbox::stereo
