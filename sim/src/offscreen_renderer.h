// Headless MuJoCo rendering: an EGL surfaceless context (Mesa), OSMesa as a fallback.
// Private to the simulator: keeps MuJoCo's and EGL's headers out of the public API.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "flyaware/core/result.h"

namespace flyaware::sim {

/// Owns a GL context and MuJoCo's render context. Not thread-safe: use from one thread.
class OffscreenRenderer {
 public:
  /// Creates the context (EGL first; OSMesa if EGL fails or FLYAWARE_GL=osmesa) and the scene.
  static Result<std::unique_ptr<OffscreenRenderer>> create(const mjModel* m, int width, int height);
  ~OffscreenRenderer();

  /// Snapshots the scene as fixed camera `camera_id` sees it (cheap; no GL calls): call it
  /// where mjData is consistent, e.g. between physics steps.
  void capture(const mjModel* m, mjData* d, int camera_id);
  /// Renders the last capture; rgb (3 * w * h) and depth (w * h, [0, 1] buffer values) come
  /// bottom row first, as OpenGL returns them. Needs the GL context current on this thread.
  void renderCaptured(unsigned char* rgb, float* depth);
  /// Releases the GL context from the calling thread, so another thread can acquire it.
  bool release();
  /// Makes the GL context current on the calling thread.
  bool acquire();
  const std::string& backend() const { return backend_; }

 private:
  OffscreenRenderer() = default;
  bool initEgl(std::string* why);
  bool initOsMesa(std::string* why);

  struct Egl;  // EGL entry points, looked up at run time
  std::unique_ptr<Egl> egl_;
  void* egl_lib_ = nullptr;
  std::string backend_;
  int width_ = 0, height_ = 0;
  void* egl_display_ = nullptr;
  void* egl_context_ = nullptr;
  void* osmesa_lib_ = nullptr;
  void* osmesa_context_ = nullptr;
  std::unique_ptr<unsigned char[]> osmesa_buffer_;
  mjvScene scene_{};
  mjvOption option_{};
  mjvCamera camera_{};
  mjrContext context_{};
  bool scene_made_ = false;
};

}  // namespace flyaware::sim
