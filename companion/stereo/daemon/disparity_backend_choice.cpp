#include "companion/stereo/daemon/disparity_backend_choice.hpp"

#include <stdexcept>

#include "companion/stereo/matcher/cpu_sgm_backend.hpp"
#include "companion/stereo/offload/offload_sgm_backend.hpp"

namespace navbox::stereo {

std::optional<BackendKind> parse_backend_kind(std::string_view name) {
  if (name == "cpu") return BackendKind::kCpu;
  if (name == "offload") return BackendKind::kOffload;
  return std::nullopt;
}

std::unique_ptr<DisparityBackend> make_disparity_backend(BackendKind kind, int width_px,
                                                         int height_px, int disparities,
                                                         const SgmOptions& sgm,
                                                         const std::string& accelerator_path,
                                                         std::string& error) {
  if (std::string e = check_sgm_setup(width_px, height_px, disparities, sgm); !e.empty()) {
    error = e;
    return nullptr;
  }
  switch (kind) {
    case BackendKind::kCpu:
      return std::make_unique<CpuSgmBackend>(width_px, height_px, disparities, sgm);
    case BackendKind::kOffload:
      try {
        return std::make_unique<OffloadSgmBackend>(width_px, height_px, disparities, sgm,
                                                   OffloadOptions{.accelerator_path = accelerator_path});
      } catch (const std::exception& e) {
        error = std::string("--backend offload: ") + e.what();
        return nullptr;
      }
  }
  error = "unknown backend";
  return nullptr;
}

}  // namespace navbox::stereo
