#include "lightlab/scene/model_import.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <unordered_map>
#include <utility>

#include <assimp/light.h>
#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "lightlab/lighting/errors.h"

namespace lightlab {
namespace {

// Every check below throws one of these; importModel adds the file name.
struct ModelError {
  std::string message;
};

[[noreturn]] void fail(std::string message) {
  throw ModelError{std::move(message)};
}

bool finite(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
bool finite(const glm::vec3& v) {
  return finite(glm::vec2(v)) && std::isfinite(v.z);
}
bool finite(const glm::vec4& v) {
  return finite(glm::vec3(v)) && std::isfinite(v.w);
}

glm::vec3 toGlm(const aiVector3D& v) {
  return {v.x, v.y, v.z};
}

// aiMatrix4x4 is row-major (a1..a4 is the first row); glm is column-major: m[column][row].
glm::mat4 toGlm(const aiMatrix4x4& a) {
  glm::mat4 m;
  for (unsigned row = 0; row < 4; ++row) {
    for (unsigned col = 0; col < 4; ++col)
      m[static_cast<int>(col)][static_cast<int>(row)] = a[row][col];
  }
  return m;
}

std::string nameOf(const aiString& s) {
  return std::string(s.C_Str(), s.length);
}

std::shared_ptr<const Mesh> convertMesh(const aiMesh& in, const std::string& name) {
  const unsigned n = in.mNumVertices;
  if (n == 0 || in.mVertices == nullptr) fail(fmt::format("mesh '{}' has no vertices", name));
  auto mesh = std::make_shared<Mesh>();
  mesh->positions.reserve(n);
  mesh->normals.reserve(n);
  for (unsigned i = 0; i < n; ++i) {
    const glm::vec3 p = toGlm(in.mVertices[i]);
    if (!finite(p)) fail(fmt::format("mesh '{}': vertex {} has a non-finite position", name, i));
    mesh->positions.push_back(p);
    glm::vec3 normal(0.0f, 0.0f, 1.0f);
    if (in.mNormals != nullptr) {
      const glm::vec3 nFile = toGlm(in.mNormals[i]);
      if (!finite(nFile))
        fail(fmt::format("mesh '{}': vertex {} has a non-finite normal", name, i));
      // The length in double: a float dot product of large finite components overflows.
      const double len = std::hypot(static_cast<double>(nFile.x), static_cast<double>(nFile.y),
                                    static_cast<double>(nFile.z));
      if (len > 0.0) normal = glm::vec3(glm::dvec3(nFile) / len);
    }
    mesh->normals.push_back(normal);
  }
  if (in.HasTextureCoords(0)) {
    mesh->texcoords.reserve(n);
    for (unsigned i = 0; i < n; ++i) {
      const glm::vec2 t(in.mTextureCoords[0][i].x, in.mTextureCoords[0][i].y);
      if (!finite(t)) fail(fmt::format("mesh '{}': vertex {} has a non-finite texcoord", name, i));
      mesh->texcoords.push_back(t);
    }
  }
  if (in.HasVertexColors(0)) {
    mesh->colors.reserve(n);
    for (unsigned i = 0; i < n; ++i) {
      const aiColor4D& c = in.mColors[0][i];
      const glm::vec4 color(c.r, c.g, c.b, c.a);
      if (!finite(color))
        fail(fmt::format("mesh '{}': vertex {} has a non-finite colour", name, i));
      mesh->colors.push_back(color);
    }
  }
  mesh->indices.reserve(std::size_t{in.mNumFaces} * 3);
  for (unsigned f = 0; f < in.mNumFaces && in.mFaces != nullptr; ++f) {
    const aiFace& face = in.mFaces[f];
    // Points and lines that survive sorting (a mixed mesh) are dropped; after triangulation no
    // face has more than 3 indices, but a malformed scene is not trusted to that.
    if (face.mNumIndices != 3 || face.mIndices == nullptr) continue;
    for (unsigned k = 0; k < 3; ++k) {
      const unsigned index = face.mIndices[k];
      if (index >= n) {
        fail(fmt::format("mesh '{}': face {} refers to vertex {} of {}", name, f, index, n));
      }
      mesh->indices.push_back(index);
    }
  }
  return mesh;
}

float clampTo(float v, float lo, float hi) {
  return std::clamp(v, lo, hi);
}

glm::vec4 rgba(const aiColor4D& c, float alpha) {
  return {c.r, c.g, c.b, alpha};
}

// The material mapping documented at importModel.
std::optional<Material> convertMaterial(const aiMaterial& in) {
  aiString name;
  in.Get(AI_MATKEY_NAME, name);
  if (nameOf(name) == AI_DEFAULT_MATERIAL_NAME) return std::nullopt;

  auto color = [&](const char* key, unsigned type, unsigned index, aiColor4D fallback) {
    aiColor4D c = fallback;
    in.Get(key, type, index, c);
    return c;
  };
  auto scalar = [&](const char* key, unsigned type, unsigned index, float fallback) {
    float v = fallback;
    in.Get(key, type, index, v);
    if (!std::isfinite(v)) fail(fmt::format("material '{}': non-finite {}", nameOf(name), key));
    return v;
  };

  float opacity = scalar(AI_MATKEY_OPACITY, 1.0f);
  Material m;
  try {
    // glTF's importer marks its materials PBR_BRDF; a base colour with a roughness is PBR too.
    int shadingModel = 0;
    aiColor4D baseProbe;
    float roughnessProbe = 0.0f;
    const bool pbr = (in.Get(AI_MATKEY_SHADING_MODEL, shadingModel) == AI_SUCCESS &&
                      shadingModel == aiShadingMode_PBR_BRDF) ||
                     (in.Get(AI_MATKEY_BASE_COLOR, baseProbe) == AI_SUCCESS &&
                      in.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughnessProbe) == AI_SUCCESS);
    if (pbr) {
      const aiColor4D base = color(
          AI_MATKEY_BASE_COLOR, color(AI_MATKEY_COLOR_DIFFUSE, aiColor4D(1.0f, 1.0f, 1.0f, 1.0f)));
      const float metallic = clampTo(scalar(AI_MATKEY_METALLIC_FACTOR, 1.0f), 0.0f, 1.0f);
      const float roughness = clampTo(scalar(AI_MATKEY_ROUGHNESS_FACTOR, 1.0f), 0.0f, 1.0f);
      const glm::vec3 baseRgb(base.r, base.g, base.b);
      const float alpha = base.a * opacity;
      m.setDiffuse(glm::vec4(baseRgb, alpha));
      m.setAmbient(glm::vec4(0.2f * baseRgb, 1.0f));
      const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), baseRgb, metallic);
      m.setSpecular(glm::vec4(f0 * (1.0f - roughness), 1.0f));
      m.setShininess(128.0f * (1.0f - roughness) * (1.0f - roughness));
      m.setEmission(rgba(color(AI_MATKEY_COLOR_EMISSIVE, aiColor4D(0.0f, 0.0f, 0.0f, 1.0f)), 1.0f));
    } else {
      const Material gl;  // OpenGL's defaults stand in for what the file leaves out
      auto glColor = [](const glm::vec4& v) { return aiColor4D(v.r, v.g, v.b, v.a); };
      m.setAmbient(rgba(color(AI_MATKEY_COLOR_AMBIENT, glColor(gl.ambient())), 1.0f));
      m.setDiffuse(rgba(color(AI_MATKEY_COLOR_DIFFUSE, glColor(gl.diffuse())), opacity));
      m.setSpecular(rgba(color(AI_MATKEY_COLOR_SPECULAR, glColor(gl.specular())), 1.0f));
      m.setEmission(rgba(color(AI_MATKEY_COLOR_EMISSIVE, glColor(gl.emission())), 1.0f));
      m.setShininess(clampTo(scalar(AI_MATKEY_SHININESS, gl.shininess()), 0.0f, 128.0f));
    }
  } catch (const ParameterError& e) {
    fail(fmt::format("material '{}': {}", nameOf(name), e.what()));
  }
  return m;
}

// The light mapping documented at importModel; modelFromNode places the light's node.
std::optional<Light> convertLight(const aiLight& in, const glm::mat4& modelFromNode) {
  if (in.mType == aiLightSource_UNDEFINED) return std::nullopt;
  Light l;
  try {
    auto rgb = [](const aiColor3D& c) { return glm::vec4(c.r, c.g, c.b, 1.0f); };
    l.setAmbient(rgb(in.mColorAmbient));
    l.setDiffuse(rgb(in.mColorDiffuse));
    l.setSpecular(rgb(in.mColorSpecular));
    const glm::vec3 p = toGlm(in.mPosition);
    const glm::vec3 d = toGlm(in.mDirection);
    switch (in.mType) {
      case aiLightSource_DIRECTIONAL:
        // GL's directional position points towards the light; Assimp's direction away from it.
        l.setPosition(glm::vec4(-d, 0.0f), modelFromNode);
        break;
      case aiLightSource_SPOT: {
        l.setPosition(glm::vec4(p, 1.0f), modelFromNode);
        l.setSpotDirection(d, modelFromNode);
        const double outer = static_cast<double>(in.mAngleOuterCone);
        const double inner = static_cast<double>(in.mAngleInnerCone);
        if (!std::isfinite(outer) || !std::isfinite(inner)) fail("non-finite spot cone angle");
        const double cutoff = std::clamp(outer / 2.0 * 180.0 / std::numbers::pi, 0.0, 90.0);
        l.setSpotCutoff(static_cast<float>(cutoff));
        double exponent = 0.0;
        if (inner < outer) {
          const double cosMid =
              std::cos(std::clamp((inner + outer) / 4.0, 0.0, std::numbers::pi / 2));
          // cos^e(mid) = 1/2. cosMid == 1 (a cone of width 0) has no finite answer: the sharpest.
          exponent = cosMid >= 1.0 ? 128.0 : cosMid <= 0.0 ? 0.0 : std::log(0.5) / std::log(cosMid);
        }
        l.setSpotExponent(static_cast<float>(std::clamp(exponent, 0.0, 128.0)));
        break;
      }
      case aiLightSource_AMBIENT:
        break;
      default:  // point, area: a point light at the light's position
        l.setPosition(glm::vec4(p, 1.0f), modelFromNode);
        break;
    }
    float kc = in.mAttenuationConstant, kl = in.mAttenuationLinear, kq = in.mAttenuationQuadratic;
    if (kc == 0.0f && kl == 0.0f && kq == 0.0f) kc = 1.0f;  // Assimp's "unset"
    l.setConstantAttenuation(kc);
    l.setLinearAttenuation(kl);
    l.setQuadraticAttenuation(kq);
  } catch (const ParameterError& e) {
    fail(fmt::format("light '{}': {}", nameOf(in.mName), e.what()));
  }
  l.setEnabled(true);
  return l;
}

ImportedModel convertScene(const aiScene& scene) {
  ImportedModel model;
  std::vector<std::shared_ptr<const Mesh>> meshes(scene.mNumMeshes);
  std::vector<bool> referenced(scene.mNumMeshes, false);
  std::vector<std::optional<Material>> materials(scene.mNumMaterials);
  std::vector<bool> materialDone(scene.mNumMaterials, false);
  std::unordered_map<std::string, glm::mat4> modelFromNamedNode;

  auto addPart = [&](unsigned meshIndex, const std::string& nodeName,
                     const glm::mat4& modelFromNode) {
    if (meshIndex >= scene.mNumMeshes || scene.mMeshes == nullptr ||
        scene.mMeshes[meshIndex] == nullptr) {
      fail(fmt::format("node '{}' refers to mesh {} of {}", nodeName, meshIndex, scene.mNumMeshes));
    }
    const aiMesh& in = *scene.mMeshes[meshIndex];
    if ((in.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) return;  // points or lines only
    const std::string meshName = nameOf(in.mName);
    const std::string name = meshName.empty() ? nodeName : meshName;
    if (!meshes[meshIndex]) meshes[meshIndex] = convertMesh(in, name);
    referenced[meshIndex] = true;
    if (meshes[meshIndex]->indices.empty()) return;
    ImportedPart part;
    part.mesh = meshes[meshIndex];
    part.name = name;
    part.worldFromObject = modelFromNode;
    const unsigned mat = in.mMaterialIndex;
    if (mat < scene.mNumMaterials && scene.mMaterials != nullptr &&
        scene.mMaterials[mat] != nullptr) {
      if (!materialDone[mat]) {
        materials[mat] = convertMaterial(*scene.mMaterials[mat]);
        materialDone[mat] = true;
      }
      part.material = materials[mat];
    }
    model.parts.push_back(std::move(part));
  };

  // Depth first, without recursion: a malformed file may nest nodes deeply.
  struct Pending {
    const aiNode* node;
    glm::mat4 modelFromParent;
  };
  std::vector<Pending> stack;
  if (scene.mRootNode != nullptr) stack.push_back({scene.mRootNode, glm::mat4(1.0f)});
  while (!stack.empty()) {
    const Pending top = stack.back();
    stack.pop_back();
    const aiNode& node = *top.node;
    const std::string nodeName = nameOf(node.mName);
    const glm::mat4 modelFromNode = top.modelFromParent * toGlm(node.mTransformation);
    for (int c = 0; c < 4; ++c) {
      if (!finite(modelFromNode[c]))
        fail(fmt::format("node '{}' has a non-finite transform", nodeName));
    }
    modelFromNamedNode.emplace(nodeName, modelFromNode);
    for (unsigned i = 0; i < node.mNumMeshes && node.mMeshes != nullptr; ++i) {
      addPart(node.mMeshes[i], nodeName, modelFromNode);
    }
    // Children pushed in reverse so that they come off the stack in file order.
    for (unsigned i = node.mNumChildren; i-- > 0;) {
      if (node.mChildren != nullptr && node.mChildren[i] != nullptr) {
        stack.push_back({node.mChildren[i], modelFromNode});
      }
    }
  }
  // A mesh no node refers to is taken as placed at the model's origin.
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    if (!referenced[i]) addPart(i, "", glm::mat4(1.0f));
  }
  if (model.parts.empty()) fail("no triangles in model");

  for (unsigned i = 0; i < scene.mNumLights && scene.mLights != nullptr; ++i) {
    if (scene.mLights[i] == nullptr) continue;
    const aiLight& in = *scene.mLights[i];
    const std::string name = nameOf(in.mName);
    // Assimp places a light by the node of the same name; without one it is at the origin.
    const auto placed = modelFromNamedNode.find(name);
    const glm::mat4 modelFromNode =
        placed == modelFromNamedNode.end() ? glm::mat4(1.0f) : placed->second;
    if (auto light = convertLight(in, modelFromNode)) model.lights.push_back({*light, name});
  }
  return model;
}

// Assimp 5.2.5's PLY reader loops forever on a header that never reaches "end_header". A file
// whose first line is PLY's magic "ply" must therefore have an end_header line before Assimp
// sees it (Assimp picks its PLY reader by that magic, whatever the extension).
void requirePlyHeaderEnd(std::ifstream& in) {
  std::string line;
  if (!std::getline(in, line)) return;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "ply") return;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 10, "end_header") == 0) return;
  }
  fail("PLY header has no end_header line");
}

}  // namespace

ImportedModel importModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  {
    // Assimp's message for a missing file does not say why; this one does.
    std::ifstream probe(path, std::ios::binary);
    if (!probe) {
      throw InputError(file, 0, 0, fmt::format("cannot open model file: {}", std::strerror(errno)));
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      throw InputError(file, 0, 0, "cannot read model file: it is a directory");
    }
    try {
      requirePlyHeaderEnd(probe);
    } catch (const ModelError& e) {
      throw InputError(file, 0, 0, e.message);
    }
  }

  Assimp::Importer importer;
  // aiProcess_SortByPType splits meshes by primitive type; convertScene skips the point and line
  // meshes. (Assimp's AI_CONFIG_PP_SBP_REMOVE would drop them but then fails a model that had
  // nothing else with "No meshes remaining" rather than saying there are no triangles.)
  // aiProcess_GenSmoothNormals leaves meshes that have normals alone.
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(file, flags);
  if (scene == nullptr) {
    std::string message = importer.GetErrorString();
    if (message.empty()) message = "cannot read model file";
    throw InputError(file, 0, 0, message);
  }
  try {
    return convertScene(*scene);
  } catch (const ModelError& e) {
    throw InputError(file, 0, 0, e.message);
  }
}

}  // namespace lightlab
