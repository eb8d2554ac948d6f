// A view: one rendered picture of a scene in the studio — drawn by the GPU renderer into a
// texture-backed framebuffer, or by the CPU renderer and uploaded — shown as an ImGui image, with
// the render time and, in difference mode, both renderers' pictures compared. Needs a current
// GL 3.3 context (the studio's window).
#pragma once

#include <string>
#include <utility>

#include "lightlab/gpu/renderer.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/image.h"
#include "lightlab/scene/scene.h"

namespace lightlab::studio {

enum class RendererKind { Gpu, Cpu };

/// The renderers every view shares.
struct Renderers {
  gpu::Renderer* gpu = nullptr;  ///< null: the GPU renderer is unavailable (CPU only)
  RendererKind kind = RendererKind::Gpu;
  bool difference = false;  ///< show |CPU − GPU| × 16 instead, with the comparison
};

class View {
 public:
  View();
  ~View();
  View(const View&) = delete;
  View& operator=(const View&) = delete;

  /// Renders `scene` (its width × height) with the chosen renderer; with `difference` both
  /// renderers run and the view shows their difference. Throws what the renderers throw.
  void render(const Scene& scene, const Renderers& renderers);
  /// Shows a picture another renderer drew (the ray tracer), its time and who drew it.
  void show(const Image& image, double milliseconds, std::string drawnBy);

  /// The GL texture to show and whether its first row is the picture's bottom (GPU output).
  unsigned texture() const { return texture_; }
  bool bottomUp() const { return bottomUp_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0; }

  /// What the view shows, top row first (read back from the GPU on first use after a render).
  const Image& image();
  /// The last render's time in milliseconds (both renderers in difference mode).
  double milliseconds() const { return milliseconds_; }
  /// Which renderer drew the last picture ("GPU", "CPU", "CPU − GPU").
  const std::string& drawnBy() const { return drawnBy_; }
  /// The CPU/GPU comparison of the last difference render.
  const ImageDiff& comparison() const { return comparison_; }

 private:
  void resize(int width, int height);
  void upload(const Image& image);

  unsigned texture_ = 0, framebuffer_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
  bool bottomUp_ = false;
  bool imageValid_ = false;
  Image image_{1, 1};
  double milliseconds_ = 0.0;
  std::string drawnBy_;
  ImageDiff comparison_{};
};

}  // namespace lightlab::studio
