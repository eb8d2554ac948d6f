// Overlays drawn over a view with ImGui's draw list: world-space lines projected through the
// view's camera (frustums, light gizmos, spot cones, wireframes, normals). Drawn in 2D on top of
// the rendered picture, so they look the same over the GPU and the CPU renderer's output.
#pragma once

#include <optional>

#include <imgui.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "lightlab/scene/scene.h"

namespace lightlab::studio {

/// Maps world points to screen pixels of a view shown at `origin` with `size` (screen pixels).
struct Projector {
  glm::mat4 clipFromWorld{1.0f};
  ImVec2 origin{0, 0};
  ImVec2 size{1, 1};

  /// The screen position, or nullopt behind the camera.
  std::optional<ImVec2> toScreen(const glm::vec3& pWorld) const;
  /// Draws a world-space segment, cut where it crosses behind the camera.
  void line(ImDrawList* list, const glm::vec3& a, const glm::vec3& b, ImU32 color,
            float thickness = 1.5f) const;
};

Projector projectorFor(const Scene& scene, ImVec2 origin, ImVec2 size);

/// `eyeScene` seen through `observer` (a camera outside it): the same objects, and every light
/// where eyeScene has it in the world (placed in world space, so the observer's camera does
/// not carry it along). The one place the studio re-expresses lights for another camera.
Scene observed(const Scene& eyeScene, const Camera& observer);

/// The eye camera of `eyeScene` seen from outside: its frustum cut at `farShown` eye units, and
/// the eye point.
void drawFrustum(ImDrawList* list, const Projector& p, const Scene& eyeScene, float farShown,
                 ImU32 color);

/// Light `light` (eye space in `eyeScene`) shown in world space: a point light as a sun-like
/// marker, a directional light as an arrow from `center` towards it, a spot as its cone.
void drawLightGizmo(ImDrawList* list, const Projector& p, const Scene& eyeScene, std::size_t light,
                    const glm::vec3& center, ImU32 color);

/// The edges of object `object`'s triangles (up to maxEdges of them).
void drawWireframe(ImDrawList* list, const Projector& p, const Scene& scene, std::size_t object,
                   ImU32 color, std::size_t maxEdges = 60000);

/// Each vertex normal of object `object` as a segment of `length` object units (what the
/// lighting uses for Gouraud and Phong; face normals for flat and interpolated shading) — only
/// those facing the camera, and with `minSpacing` > 0 pixels at most one normal starting in
/// each minSpacing × minSpacing cell of the view (a fine mesh stays readable).
void drawNormals(ImDrawList* list, const Projector& p, const Scene& scene, std::size_t object,
                 float length, bool faceNormals, ImU32 color, std::size_t maxNormals = 20000,
                 float minSpacing = 0.0f);

}  // namespace lightlab::studio
