// The context's core: creation with OpenGL's initial state, the error flag, the drawing surface
// and its pipeline, and the raster::PipelineState a draw or a clear hands to the pipeline (built
// from the raster, lighting and texture groups).
#include "lightlab/gl/context.h"

#include <algorithm>
#include <utility>

#include "lightlab/gl/glext_lightlab.h"

namespace lightlab::gl {

namespace {

DepthFunc toDepthFunc(GLenum f) {
  return fromGl(kDepthFuncNames, f).value_or(DepthFunc::Always);
}

}  // namespace

struct Context::PipelineSink final : PrimitiveSink {
  explicit PipelineSink(raster::Pipeline& p) : pipeline(p) {}
  void setState(const raster::PipelineState& state) override { pipeline.setState(state); }
  void triangle(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1,
                const raster::PipelineVertex& v2, int provoking) override {
    pipeline.triangle(v0, v1, v2, provoking);
  }
  void line(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1) override {
    pipeline.line(v0, v1);
  }
  void stripLine(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1,
                 bool continueStipple) override {
    pipeline.line(v0, v1, continueStipple);
  }
  void point(const raster::PipelineVertex& v) override { pipeline.point(v); }
  raster::Pipeline& pipeline;
};

Context::Context(int depthBits, std::shared_ptr<SharedObjects> shared)
    : depthBits_(depthBits),
      shared_(shared ? std::move(shared) : std::make_shared<SharedObjects>()) {
  for (int i = 0; i < kMaxLights; ++i)
    lighting_.state.edit().lights[static_cast<std::size_t>(i)] = Light::makeDefault(i);
  shared_->textures.try_emplace(0);
  for (GLenum cap : kInertCaps) inertCaps_[cap] = cap == GL_DITHER || cap == GL_MULTISAMPLE;
}

Context::~Context() {
  shadowRecording_.reset();  // (discarded: nothing reads the framebuffer any more)
  pipelineSink_.reset();
  pipeline_.reset();
}

void Context::error(GLenum e) {
  if (error_ == GL_NO_ERROR) error_ = e;
}

GLenum Context::getError() {
  if (inBegin_) {
    // GL 2.1 §2.6.3: GetError is not allowed between Begin and End.
    error(GL_INVALID_OPERATION);
    return GL_NO_ERROR;
  }
  return std::exchange(error_, static_cast<GLenum>(GL_NO_ERROR));
}

void Context::bindSurface(int width, int height) {
  // (A binding whose allocation failed left no pipeline: the next one builds it again.)
  if (!pipeline_ || framebuffer_->width != width || framebuffer_->height != height) {
    drawShadowed();  // into the old surface, as if drawn before the change
    releaseShadowTargets();
    pipelineSink_.reset();
    pipeline_.reset();
    framebuffer_ = std::make_unique<raster::Framebuffer>(width, height);
    if (stencilBits_ > 0) framebuffer_->addStencil();
    raster::PipelineOptions options;
    options.threads = threads_;
    pipeline_ = std::make_unique<raster::Pipeline>(*framebuffer_, options);
    pipelineSink_ = std::make_unique<PipelineSink>(*pipeline_);
  }
  if (!viewport_.set) {
    viewport_.box = {0, 0, width, height};
    raster_.scissor = viewport_.box;
    viewport_.set = true;
  }
}

raster::Framebuffer* Context::framebuffer() {
  if (!pipeline_) return nullptr;
  drawShadowed();
  pipeline_->flush();
  return framebuffer_.get();
}

raster::PipelineStats Context::stats() const {
  return pipeline_ ? pipeline_->stats() : raster::PipelineStats{};
}

PrimitiveSink& Context::sink() {
  return testSink_ ? *testSink_ : *pipelineSink_;
}

void Context::finish() {
  if (refuses()) return;
  drawShadowed();
  if (pipeline_) pipeline_->flush();
  if (onFlush) onFlush();
}

raster::PipelineState Context::pipelineState(bool forDraw, bool boundByViewport) {
  raster::PipelineState s;
  s.viewport = viewport_.box;
  s.depthNear = static_cast<float>(viewport_.depthNear);
  s.depthFar = static_cast<float>(viewport_.depthFar);
  // Without a depth buffer the depth test always passes (GL 2.1 §4.1.6).
  s.depthTest = raster_.depthTest && depthBits_ > 0;
  s.depthFunc = toDepthFunc(raster_.depthFunc);
  s.depthMask = raster_.depthMask;
  // glDrawBuffer(GL_NONE): no colour buffer is written (GL 2.1 §4.2.1).
  s.colorMask = small.drawBuffer == GL_NONE ? glm::bvec4(false) : raster_.colorMask;
  s.ops = fragmentOps(fragment_, stencilBits_);
  if (raster_.scissorTest) s.scissor = raster_.scissor;
  if (forDraw && boundByViewport) {
    // GL clips primitives to the view volume, which confines their fragments to the viewport;
    // the pipeline clips to a guard band only, so the viewport also bounds the scissor box
    // (as llvmpipe bounds rasterization by its viewport's draw region).
    const raster::PixelRect box = s.scissor.value_or(viewport_.box);
    const int x0 = std::max(box.x, viewport_.box.x), y0 = std::max(box.y, viewport_.box.y);
    const int x1 = std::min(box.x + box.width, viewport_.box.x + viewport_.box.width);
    const int y1 = std::min(box.y + box.height, viewport_.box.y + viewport_.box.height);
    s.scissor = raster::PixelRect{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  }
  if (raster_.cullFace) {
    s.cull = fromGl(kCullNames, raster_.cullFaceMode).value_or(CullMode::FrontAndBack);
  }
  s.frontFace = fromGl(kFrontFaceNames, raster_.frontFace).value_or(FrontFace::CounterClockwise);
  if (forDraw) toClipSpace(clipPlanes_, projection(), s);
  s.twoSide = lighting_.enabled && lighting_.state.get().model.twoSide;
  switch (lighting_.shadeModel) {
    case GL_FLAT:
      s.shadeMode = raster::ShadeMode::Flat;
      break;
    case GL_PHONG_LIGHTLAB:
      // Per-pixel lighting needs lighting: without it the colour interpolates as GL_SMOOTH.
      s.shadeMode = lighting_.enabled ? raster::ShadeMode::PerPixel : raster::ShadeMode::Smooth;
      break;
    default:
      s.shadeMode = raster::ShadeMode::Smooth;
      break;
  }
  if (s.shadeMode == raster::ShadeMode::PerPixel) {
    s.lighting = lightingSnapshot();
    s.variant = lighting_.variant;
  }
  if (texturing_.enabled2D || texturing_.enabled1D) s.texture = sampledTexture();
  s.texEnv = texEnvMode();
  s.texEnvColor = texturing_.envColor;
  s.fog = fog.forDraw();
  lines.forDraw(s, raster_.lineWidth, raster_.pointSize);
  if (forDraw) {
    // llvmpipe offsets only when factor or units is non-zero (lp_state_setup.c).
    if (polygon_.offsetFill && (polygon_.offsetFactor != 0.0f || polygon_.offsetUnits != 0.0f)) {
      s.polygonOffset = raster::PolygonOffset{
          polygon_.offsetFactor,
          float(double(polygon_.offsetUnits) * raster::polygonOffsetUnitScale(depthBits_))};
    }
    if (polygon_.stippleEnabled) s.polygonStipple = polygon_.stipple;
  }
  return s;
}

}  // namespace lightlab::gl
