// The attribute stacks (GL 1.1 §6.1.12, GL 2.1 §6.1.14): which Context state glPushAttrib and
// glPushClientAttrib save for each group bit, listed once here, and the stacks themselves (one
// Context member). context_attrib.cpp expands the lists into the saved nodes, the pushes and the
// pops, in Mesa 22.3's order (main/attrib.c), so that a field added here is pushed, popped and
// restored with no other edit.
#pragma once

#include <GL/gl.h>

#include <memory>
#include <vector>

namespace lightlab::gl {

/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: Mesa's MAX_ATTRIB_STACK_DEPTH
/// and MAX_CLIENT_ATTRIB_STACK_DEPTH (GL asks for at least 16 of each).
inline constexpr int kMaxAttribStackDepth = 16;
inline constexpr int kMaxClientAttribStackDepth = 16;

struct AttribNode;        // one glPushAttrib: context_attrib.cpp
struct ClientAttribNode;  // one glPushClientAttrib

/// The server and client attribute stacks, top last.
struct AttribStacks {
  std::vector<std::shared_ptr<AttribNode>> server;
  std::vector<std::shared_ptr<ClientAttribNode>> client;
};

// Every piece of state glPushAttrib saves, group by group, in the order glPopAttrib restores it
// (Mesa's _mesa_PopAttrib: accum, colour buffer, current, depth, enable, eval, fog, hint,
// lighting, line, list, pixel mode, point, polygon, polygon stipple, scissor, stencil, texture,
// transform, viewport). Each entry is one line; the code it expands to sees the Context as `c`
// (its private members included) and the helpers of context_attrib.cpp:
//   FIELD(bit, name, member)    c.member, an lvalue: copied on push, assigned back on pop.
//   PROP(bit, name, get, set)   a value the expression `get` reads on push and the expression
//                               `set` gives back on pop, reading it as `v` (for state with side
//                               effects or derived data to keep right).
//   CAP(bit, cap)               a capability through Context::capabilityTable(): read on push,
//                               set on pop when it differs (Mesa's TEST_AND_UPDATE), whatever
//                               member holds it — so a switch that gets its own field later
//                               needs no edit here.
//   CAPS(bit)                   every capability glEnable sets (GL_ENABLE_BIT), in the table's
//                               order: a capability added to the table is in GL_ENABLE_BIT.
// `name` is any identifier unique in the list. GL 2.1's tables 6.5–6.31 give each state's group
// (the "Attribute" column); what Mesa leaves out is left out (evaluator control points, the
// pixel maps, the matrices: those have no group).
// To add a field: one FIELD (or CAP) line under its group's comment.
#define LIGHTLAB_GL_ATTRIB_GROUPS(FIELD, PROP, CAP, CAPS)                                       \
  /* GL_ACCUM_BUFFER_BIT: the accumulation buffer's clear value */                              \
  FIELD(GL_ACCUM_BUFFER_BIT, accumClear, pixels_.accum.clear)                                   \
  /* GL_COLOR_BUFFER_BIT: the clear colour, masks, alpha test, blending, logic op, dither */    \
  FIELD(GL_COLOR_BUFFER_BIT, clearColor, raster_.clearColor)                                    \
  FIELD(GL_COLOR_BUFFER_BIT, colorMask, raster_.colorMask)                                      \
  CAP(GL_COLOR_BUFFER_BIT, GL_ALPHA_TEST)                                                       \
  FIELD(GL_COLOR_BUFFER_BIT, alphaFunc, fragment_.alphaFunc)                                    \
  FIELD(GL_COLOR_BUFFER_BIT, alphaRef, fragment_.alphaRef)                                      \
  CAP(GL_COLOR_BUFFER_BIT, GL_BLEND)                                                            \
  FIELD(GL_COLOR_BUFFER_BIT, blendSrc, fragment_.blendSrc)                                      \
  FIELD(GL_COLOR_BUFFER_BIT, blendDst, fragment_.blendDst)                                      \
  FIELD(GL_COLOR_BUFFER_BIT, blendEquation, fragment_.blendEquation)                            \
  FIELD(GL_COLOR_BUFFER_BIT, blendColor, fragment_.blendColor)                                  \
  FIELD(GL_COLOR_BUFFER_BIT, logicOp, fragment_.logicOp)                                        \
  CAP(GL_COLOR_BUFFER_BIT, GL_COLOR_LOGIC_OP)                                                   \
  CAP(GL_COLOR_BUFFER_BIT, GL_INDEX_LOGIC_OP)                                                   \
  CAP(GL_COLOR_BUFFER_BIT, GL_DITHER)                                                           \
  FIELD(GL_COLOR_BUFFER_BIT, clearIndex, small.clearIndex)                                      \
  FIELD(GL_COLOR_BUFFER_BIT, indexMask, small.indexMask)                                        \
  FIELD(GL_COLOR_BUFFER_BIT, drawBuffer, small.drawBuffer)                                      \
  /* GL_CURRENT_BIT: the current colour, normal, texture coordinates; the raster position */    \
  PROP(GL_CURRENT_BIT, current, c.current_, (c.current_ = v, c.applyColorMaterial()))           \
  FIELD(GL_CURRENT_BIT, rasterPosition, pixels_.raster)                                         \
  FIELD(GL_CURRENT_BIT, currentIndex, small.index)                                              \
  FIELD(GL_CURRENT_BIT, edgeFlag, small.edgeFlag)                                               \
  /* GL_DEPTH_BUFFER_BIT */                                                                     \
  FIELD(GL_DEPTH_BUFFER_BIT, depthFunc, raster_.depthFunc)                                      \
  FIELD(GL_DEPTH_BUFFER_BIT, clearDepth, raster_.clearDepth)                                    \
  CAP(GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST)                                                       \
  FIELD(GL_DEPTH_BUFFER_BIT, depthMask, raster_.depthMask)                                      \
  /* GL_ENABLE_BIT: every switch */                                                             \
  CAPS(GL_ENABLE_BIT)                                                                           \
  /* GL_EVAL_BIT: the maps' switches, the grids, GL_AUTO_NORMAL (not the control points) */     \
  FIELD(GL_EVAL_BIT, evalEnabled1, eval_.enabled1)                                              \
  FIELD(GL_EVAL_BIT, evalEnabled2, eval_.enabled2)                                              \
  FIELD(GL_EVAL_BIT, autoNormal, eval_.autoNormal)                                              \
  FIELD(GL_EVAL_BIT, grid1un, eval_.grid1un)                                                    \
  FIELD(GL_EVAL_BIT, grid1u1, eval_.grid1u1)                                                    \
  FIELD(GL_EVAL_BIT, grid1u2, eval_.grid1u2)                                                    \
  FIELD(GL_EVAL_BIT, grid1du, eval_.grid1du)                                                    \
  FIELD(GL_EVAL_BIT, grid2un, eval_.grid2un)                                                    \
  FIELD(GL_EVAL_BIT, grid2vn, eval_.grid2vn)                                                    \
  FIELD(GL_EVAL_BIT, grid2u1, eval_.grid2u1)                                                    \
  FIELD(GL_EVAL_BIT, grid2u2, eval_.grid2u2)                                                    \
  FIELD(GL_EVAL_BIT, grid2du, eval_.grid2du)                                                    \
  FIELD(GL_EVAL_BIT, grid2v1, eval_.grid2v1)                                                    \
  FIELD(GL_EVAL_BIT, grid2v2, eval_.grid2v2)                                                    \
  FIELD(GL_EVAL_BIT, grid2dv, eval_.grid2dv)                                                    \
  /* GL_FOG_BIT */                                                                              \
  CAP(GL_FOG_BIT, GL_FOG)                                                                       \
  FIELD(GL_FOG_BIT, fogColor, fog.color)                                                        \
  FIELD(GL_FOG_BIT, fogDensity, fog.density)                                                    \
  FIELD(GL_FOG_BIT, fogStart, fog.start)                                                        \
  FIELD(GL_FOG_BIT, fogEnd, fog.end)                                                            \
  FIELD(GL_FOG_BIT, fogIndex, fog.index)                                                        \
  FIELD(GL_FOG_BIT, fogMode, fog.mode)                                                          \
  /* GL_HINT_BIT (fog, line and point smooth; the others glHint only checks) */                 \
  FIELD(GL_HINT_BIT, fogHint, fog.hint)                                                         \
  FIELD(GL_HINT_BIT, lineSmoothHint, small.lineSmoothHint)                                      \
  FIELD(GL_HINT_BIT, pointSmoothHint, small.pointSmoothHint)                                    \
  FIELD(GL_HINT_BIT, perspectiveHint, small.perspectiveHint)                                    \
  FIELD(GL_HINT_BIT, polygonSmoothHint, small.polygonSmoothHint)                                \
  FIELD(GL_HINT_BIT, textureCompressionHint, small.textureCompressionHint)                      \
  /* GL_LIGHTING_BIT: lights (with their switches), materials, the light model, colour */       \
  /* material (with GL_COLOR_MATERIAL), GL_LIGHTING, the shade model; lightlab's variant and */ \
  /* shadow parameters */                                                                       \
  FIELD(GL_LIGHTING_BIT, lightingEnabled, lighting_.enabled)                                    \
  PROP(GL_LIGHTING_BIT, lightingState, c.lighting_.state.get(), c.lighting_.state.edit() = v)   \
  FIELD(GL_LIGHTING_BIT, shadeModel, lighting_.shadeModel)                                      \
  FIELD(GL_LIGHTING_BIT, lightingVariant, lighting_.variant)                                    \
  FIELD(GL_LIGHTING_BIT, shadowLights, shadows_.lights)                                         \
  FIELD(GL_LIGHTING_BIT, shadowPcfSize, shadows_.pcfSize)                                       \
  FIELD(GL_LIGHTING_BIT, colorIndexes, small.colorIndexes)                                      \
  /* GL_LINE_BIT */                                                                             \
  CAP(GL_LINE_BIT, GL_LINE_SMOOTH)                                                              \
  CAP(GL_LINE_BIT, GL_LINE_STIPPLE)                                                             \
  FIELD(GL_LINE_BIT, lineWidth, raster_.lineWidth)                                              \
  FIELD(GL_LINE_BIT, lineStippleRepeat, lines.stippleRepeat)                                    \
  FIELD(GL_LINE_BIT, lineStipplePattern, lines.stipplePattern)                                  \
  /* GL_LIST_BIT */                                                                             \
  FIELD(GL_LIST_BIT, listBase, lists_.base)                                                     \
  /* GL_PIXEL_MODE_BIT: zoom and transfer (not the pixel maps, as Mesa) */                      \
  FIELD(GL_PIXEL_MODE_BIT, zoomX, pixels_.zoomX)                                                \
  FIELD(GL_PIXEL_MODE_BIT, zoomY, pixels_.zoomY)                                                \
  FIELD(GL_PIXEL_MODE_BIT, pixelTransfer, pixels_.transfer)                                     \
  FIELD(GL_PIXEL_MODE_BIT, readBuffer, small.readBuffer)                                        \
  /* GL_POINT_BIT */                                                                            \
  FIELD(GL_POINT_BIT, pointSize, raster_.pointSize)                                             \
  CAP(GL_POINT_BIT, GL_POINT_SMOOTH)                                                            \
  /* GL_POLYGON_BIT */                                                                          \
  FIELD(GL_POLYGON_BIT, cullFaceMode, raster_.cullFaceMode)                                     \
  FIELD(GL_POLYGON_BIT, frontFace, raster_.frontFace)                                           \
  FIELD(GL_POLYGON_BIT, polygonFrontMode, polygon_.frontMode)                                   \
  FIELD(GL_POLYGON_BIT, polygonBackMode, polygon_.backMode)                                     \
  FIELD(GL_POLYGON_BIT, polygonOffsetFactor, polygon_.offsetFactor)                             \
  FIELD(GL_POLYGON_BIT, polygonOffsetUnits, polygon_.offsetUnits)                               \
  CAP(GL_POLYGON_BIT, GL_POLYGON_SMOOTH)                                                        \
  CAP(GL_POLYGON_BIT, GL_POLYGON_STIPPLE)                                                       \
  CAP(GL_POLYGON_BIT, GL_CULL_FACE)                                                             \
  CAP(GL_POLYGON_BIT, GL_POLYGON_OFFSET_POINT)                                                  \
  CAP(GL_POLYGON_BIT, GL_POLYGON_OFFSET_LINE)                                                   \
  CAP(GL_POLYGON_BIT, GL_POLYGON_OFFSET_FILL)                                                   \
  /* GL_POLYGON_STIPPLE_BIT: the stipple pattern */                                             \
  FIELD(GL_POLYGON_STIPPLE_BIT, polygonStipple, polygon_.stipple)                               \
  /* GL_SCISSOR_BIT */                                                                          \
  FIELD(GL_SCISSOR_BIT, scissorBox, raster_.scissor)                                            \
  CAP(GL_SCISSOR_BIT, GL_SCISSOR_TEST)                                                          \
  /* GL_STENCIL_BUFFER_BIT */                                                                   \
  CAP(GL_STENCIL_BUFFER_BIT, GL_STENCIL_TEST)                                                   \
  FIELD(GL_STENCIL_BUFFER_BIT, clearStencil, fragment_.clearStencil)                            \
  FIELD(GL_STENCIL_BUFFER_BIT, stencilFunc, fragment_.stencilFunc)                              \
  FIELD(GL_STENCIL_BUFFER_BIT, stencilRef, fragment_.stencilRef)                                \
  FIELD(GL_STENCIL_BUFFER_BIT, stencilValueMask, fragment_.stencilValueMask)                    \
  FIELD(GL_STENCIL_BUFFER_BIT, stencilWriteMask, fragment_.stencilWriteMask)                    \
  FIELD(GL_STENCIL_BUFFER_BIT, stencilFail, fragment_.stencilFail)                              \
  FIELD(GL_STENCIL_BUFFER_BIT, stencilDepthFail, fragment_.depthFail)                           \
  FIELD(GL_STENCIL_BUFFER_BIT, stencilDepthPass, fragment_.depthPass)                           \
  /* GL_TRANSFORM_BIT: the matrix mode, the clip planes (with their switches), normals */       \
  FIELD(GL_TRANSFORM_BIT, matrixMode, transform_.matrixMode)                                    \
  FIELD(GL_TRANSFORM_BIT, clipPlanes, clipPlanes_)                                              \
  PROP(GL_TRANSFORM_BIT, normalize, c.transform_.normalize, setNormalize(c, v, false))          \
  PROP(GL_TRANSFORM_BIT, rescaleNormal, c.transform_.rescaleNormal, setNormalize(c, v, true))   \
  /* GL_TEXTURE_BIT: the switches, environment, texgen (with its switches), the bindings and */ \
  /* the bound objects' parameters */                                                           \
  FIELD(GL_TEXTURE_BIT, texture1D, texturing_.enabled1D)                                        \
  FIELD(GL_TEXTURE_BIT, texture2D, texturing_.enabled2D)                                        \
  FIELD(GL_TEXTURE_BIT, texEnvMode, texturing_.envMode)                                         \
  FIELD(GL_TEXTURE_BIT, texEnvColor, texturing_.envColor)                                       \
  FIELD(GL_TEXTURE_BIT, texGen, texturing_.gen)                                                 \
  PROP(GL_TEXTURE_BIT, textures, saveTextures(c), restoreTextures(c, v))                        \
  /* GL_VIEWPORT_BIT */                                                                         \
  FIELD(GL_VIEWPORT_BIT, viewportBox, viewport_.box)                                            \
  FIELD(GL_VIEWPORT_BIT, depthNear, viewport_.depthNear)                                        \
  FIELD(GL_VIEWPORT_BIT, depthFar, viewport_.depthFar)

// The texture object parameters GL_TEXTURE_BIT saves for each bound object (GL 2.1 table 6.22:
// everything but the images), as TEXPARAM(member of TextureObject). One line per parameter.
#define LIGHTLAB_GL_TEXTURE_PARAMS(TEXPARAM) \
  TEXPARAM(minFilter)                        \
  TEXPARAM(magFilter)                        \
  TEXPARAM(wrapS)                            \
  TEXPARAM(wrapT)                            \
  TEXPARAM(borderColor)                      \
  TEXPARAM(priority)

// What glPushClientAttrib saves, as FIELD(bit, name, member) above.
#define LIGHTLAB_GL_CLIENT_ATTRIB_GROUPS(FIELD)                          \
  /* GL_CLIENT_PIXEL_STORE_BIT: glPixelStore's pack and unpack modes */  \
  FIELD(GL_CLIENT_PIXEL_STORE_BIT, pack, pixels_.pack)                   \
  FIELD(GL_CLIENT_PIXEL_STORE_BIT, unpack, pixels_.unpack)               \
  /* GL_CLIENT_VERTEX_ARRAY_BIT: every array, enabled or not, pointer */ \
  FIELD(GL_CLIENT_VERTEX_ARRAY_BIT, arrays, client_)                     \
  FIELD(GL_CLIENT_VERTEX_ARRAY_BIT, indexArray, small.indexArray)        \
  FIELD(GL_CLIENT_VERTEX_ARRAY_BIT, edgeFlagArray, small.edgeFlagArray)

}  // namespace lightlab::gl
