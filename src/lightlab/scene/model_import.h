// Model import: reads a 3D model file (OBJ+MTL, PLY, STL, glTF 2.0, COLLADA and whatever else
// Assimp reads) into lightlab's plain data: triangle meshes with their model-space placement,
// OpenGL fixed-function materials and lights. Assimp parses; this module triangulates, checks
// every value it hands on (finite, indices in range) and maps materials and lights onto GL's.
// Problems with the file come out as InputError; nothing malformed crashes or slips through.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "lightlab/geometry/mesh.h"
#include "lightlab/lighting/light.h"
#include "lightlab/lighting/material.h"
#include "lightlab/scene/input_error.h"

namespace lightlab {

/// One mesh placed in the model. Parts that instance the same mesh share it.
struct ImportedPart {
  /// Object-space triangles: normals unit length (from the file, normalized, or smooth normals
  /// Assimp generates where the file has none; a zero normal, as a vertex that only degenerate
  /// triangles touch gets, becomes (0, 0, 1)), texcoords from the first UV channel, colors from
  /// the first vertex-colour channel (each empty when the file has none).
  std::shared_ptr<const Mesh> mesh;
  /// The mesh's material mapped onto OpenGL's (see importModel); nullopt when the file gives the
  /// mesh none (Assimp's "DefaultMaterial").
  std::optional<Material> material;
  /// The mesh's name, or its node's when the mesh has none.
  std::string name;
  /// The product of the node transforms from the model's root down to the mesh's node: model
  /// space from object space.
  glm::mat4 worldFromObject{1.0f};
};

/// A light of the model, in the model's space (its node transform applied), enabled.
struct ImportedLight {
  Light light;
  std::string name;
};

struct ImportedModel {
  std::vector<ImportedPart> parts;  ///< one per (mesh, node referencing it), depth-first order
  std::vector<ImportedLight> lights;
  /// What the file asked for and did not get, each naming the file (and line where known), for
  /// the caller to show: an OBJ's material library that is missing, a `usemtl` naming a material
  /// no library defines (both leave the faces Assimp's default grey), a file refused because it
  /// lies outside the model's directory or is not a regular file.
  std::vector<std::string> warnings;
};

/// How long importModel lets a model take by default, in seconds: far more than any file within
/// kMaxModelFileBytes (input_file.h) needs, so that only a reader's hang reaches it.
inline constexpr double kModelImportSeconds = 60.0;

/// Reads the model file at `path`; the format is chosen by Assimp from the extension and
/// contents. Points and lines are dropped, polygons triangulated, identical vertices joined.
///
/// Bounds. The file must be a regular file of at most kMaxModelFileBytes (input_file.h), and so
/// must every file it refers to (an OBJ's MTL, a glTF's buffers), which must also lie in the
/// model's directory or below it (after symbolic links): a model cannot make the importer read
/// /etc/passwd or a device. A PLY header's element counts must fit the file (ply_header.h).
/// Assimp runs in a child process (fork) that sends the model back over a pipe; after
/// `timeLimitSeconds` it is killed and importModel throws, so that no hang of Assimp's own can
/// hold the caller. timeLimitSeconds <= 0 imports in this process, without a limit (a fuzzer's
/// coverage needs that).
///
/// Materials. Phong-style materials (OBJ/MTL, COLLADA, PLY, ...) map straight across:
/// Ka → ambient, Kd → diffuse, Ks → specular, Ke → emission, Ns → shininess clamped to [0, 128]
/// (GL_SHININESS's range; MTL allows up to 1000), d (opacity) → the diffuse alpha, which is the
/// alpha OpenGL gives a lit vertex (GL 2.1 §2.14.1); the other alphas are 1.
/// glTF 2.0 metallic-roughness materials have no GL equivalent; this is an approximation, not a
/// conversion: diffuse = base colour (its alpha times opacity), ambient = 0.2 · base colour,
/// emission = emissive factor, specular = mix(0.04, base colour, metallic) · (1 − roughness)
/// (the F0 reflectance a PBR shader would use, dimmed as the surface roughens), shininess =
/// 128 · (1 − roughness)² (a smooth surface gets GL's tightest highlight). Textures are ignored.
///
/// Lights. Colours from aiLight's diffuse/specular/ambient (alpha 1); attenuation from its
/// constant/linear/quadratic factors, except that all three 0 (Assimp's "unset") becomes GL's
/// default (1, 0, 0). Directional: position = (−direction, 0). Point and area lights: position
/// (p, 1), not a spot. Spot: position (p, 1), spot direction = aiLight's direction; Assimp
/// documents the cone angles as full angles, so GL_SPOT_CUTOFF = outer / 2 in degrees, clamped
/// to [0, 90]; GL's cone has no inner angle, so the exponent is chosen to make cos^e fall to 1/2
/// halfway across the penumbra: e = ln(1/2) / ln(cos((inner + outer) / 4)), clamped to [0, 128],
/// and e = 0 (a hard-edged cone) when inner ≥ outer. Ambient lights keep the default direction
/// and only their colours. Lights of undefined type are skipped.
///
/// Throws InputError naming `path` as given, without a position (unless said):
///   "cannot open model file: <strerror>" when the file cannot be opened (e.g. "No such file or
///   directory"), and requireRegularFile's messages for a directory, device, FIFO or a file
///   too large;
///   plyHeaderProblem's messages ("PLY header has no end_header line", which would hang
///   Assimp 5.2.5, and counts the file cannot hold), checked before Assimp reads it;
///   "importing the model took longer than 60 s (the limit); it was stopped";
///   "it refers to \"/etc/passwd\", outside the model's directory ..." when Assimp failed after
///   a refused file; for a .gltf that is not valid JSON, the syntax error at its line:column;
///   "out of memory importing the model (...)" for the bare "std::bad_alloc" of Assimp;
///   Assimp's own message when it cannot read the file otherwise; "no triangles in model"
///   when nothing is left after dropping points and lines; a description for any non-finite
///   position/normal/texcoord/colour/transform, out-of-range index or material or light value
///   OpenGL rejects; and "the importer crashed (signal N: ...)" should Assimp crash.
ImportedModel importModel(const std::filesystem::path& path,
                          double timeLimitSeconds = kModelImportSeconds);

}  // namespace lightlab
