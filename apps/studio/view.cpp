#include "view.h"

#include <chrono>
#include <vector>

#include <epoxy/gl.h>

#include "lightlab/image/hdr.h"
#include "lightlab/render/render.h"

namespace lightlab::studio {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Saves and restores the framebuffer binding and viewport around the GPU renderer's draw, which
// the ImGui backend relies on.
struct FramebufferScope {
  GLint framebuffer = 0;
  GLint viewport[4] = {0, 0, 0, 0};
  FramebufferScope() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
  }
  ~FramebufferScope() {
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  }
};

}  // namespace

View::View() = default;

View::~View() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  if (depth_ != 0) glDeleteRenderbuffers(1, &depth_);
  if (texture_ != 0) glDeleteTextures(1, &texture_);
}

void View::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (texture_ == 0) {
    glGenTextures(1, &texture_);
    glGenRenderbuffers(1, &depth_);
    glGenFramebuffers(1, &framebuffer_);
  }
  GLint previousTexture = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  {
    const FramebufferScope keep;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  }
  width_ = width;
  height_ = height;
}

void View::upload(const Image& image) {
  GLint previousTexture = 0, previousAlignment = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &previousAlignment);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width(), image.height(), GL_RGBA, GL_UNSIGNED_BYTE,
                  image.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, previousAlignment);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));
  bottomUp_ = false;  // Image rows are top first
}

void View::render(const Scene& scene, const Renderers& renderers) {
  resize(scene.width, scene.height);
  const auto t0 = std::chrono::steady_clock::now();
  const bool useGpu =
      renderers.gpu != nullptr && (renderers.kind == RendererKind::Gpu || renderers.difference);
  if (renderers.difference && renderers.gpu != nullptr) {
    Image cpu = raster::render(scene);
    Image gpuImage = renderers.gpu->render(scene);
    toneMapInPlace(cpu, scene.toneMap);
    toneMapInPlace(gpuImage, scene.toneMap);
    milliseconds_ = millisecondsSince(t0);
    comparison_ = compareImages(cpu, gpuImage, 2);
    image_ = diffImage(cpu, gpuImage, 16);
    upload(image_);
    imageValid_ = true;
    drawnBy_ = "|CPU - GPU| x 16";
    return;
  }
  if (useGpu && !scene.toneMap.identity()) {
    // The tone map is applied to the picture read back (image/hdr.h), as the CPU's is.
    image_ = renderers.gpu->render(scene);
    toneMapInPlace(image_, scene.toneMap);
    milliseconds_ = millisecondsSince(t0);
    upload(image_);
    imageValid_ = true;
    drawnBy_ = "GPU";
    return;
  }
  if (useGpu) {
    {
      const FramebufferScope keep;
      glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
      renderers.gpu->draw(scene, 0, 0);
      glFinish();  // so the time below is the GPU's, not the submission's
    }
    milliseconds_ = millisecondsSince(t0);
    bottomUp_ = true;
    imageValid_ = false;
    drawnBy_ = "GPU";
    return;
  }
  image_ = raster::render(scene);
  toneMapInPlace(image_, scene.toneMap);  // the scene's tone map (image/hdr.h)
  milliseconds_ = millisecondsSince(t0);
  upload(image_);
  imageValid_ = true;
  drawnBy_ = "CPU";
}

void View::show(const Image& image, double milliseconds, std::string drawnBy) {
  resize(image.width(), image.height());
  image_ = image;
  upload(image_);
  imageValid_ = true;
  milliseconds_ = milliseconds;
  drawnBy_ = std::move(drawnBy);
}

const Image& View::image() {
  if (!imageValid_ && width_ > 0) {
    std::vector<unsigned char> rgba(static_cast<std::size_t>(width_) *
                                    static_cast<std::size_t>(height_) * 4);
    const FramebufferScope keep;
    GLint previousAlignment = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &previousAlignment);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelStorei(GL_PACK_ALIGNMENT, previousAlignment);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    image_ = Image::fromBottomUp(rgba.data(), width_, height_);
    imageValid_ = true;
  }
  return image_;
}

}  // namespace lightlab::studio
