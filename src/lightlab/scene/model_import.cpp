#include "lightlab/scene/model_import.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <utility>

#include <assimp/DefaultIOSystem.h>
#include <assimp/light.h>
#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "lightlab/lighting/errors.h"
#include "lightlab/scene/child_process.h"
#include "lightlab/scene/input_file.h"
#include "lightlab/scene/json_reader.h"
#include "lightlab/scene/ply_header.h"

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

// convertScene's state: the meshes and materials converted so far (each once, however many
// nodes use it) and the model's placement of each named node, for the lights.
class SceneConverter {
 public:
  explicit SceneConverter(const aiScene& scene)
      : scene_(scene),
        meshes_(scene.mNumMeshes),
        referenced_(scene.mNumMeshes, false),
        materials_(scene.mNumMaterials),
        materialDone_(scene.mNumMaterials, false) {}

  // Every node's meshes as parts, depth first in file order, then the meshes no node uses.
  void addParts() {
    // Depth first, without recursion: a malformed file may nest nodes deeply.
    struct Pending {
      const aiNode* node;
      glm::mat4 modelFromParent;
    };
    std::vector<Pending> stack;
    if (scene_.mRootNode != nullptr) stack.push_back({scene_.mRootNode, glm::mat4(1.0f)});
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
      modelFromNamedNode_.emplace(nodeName, modelFromNode);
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
    for (unsigned i = 0; i < scene_.mNumMeshes; ++i) {
      if (!referenced_[i]) addPart(i, "", glm::mat4(1.0f));
    }
  }

  // The scene's lights, each placed by the node of its name (after addParts).
  void addLights() {
    for (unsigned i = 0; i < scene_.mNumLights && scene_.mLights != nullptr; ++i) {
      if (scene_.mLights[i] == nullptr) continue;
      const aiLight& in = *scene_.mLights[i];
      const std::string name = nameOf(in.mName);
      // Assimp places a light by the node of the same name; without one it is at the origin.
      const auto placed = modelFromNamedNode_.find(name);
      const glm::mat4 modelFromNode =
          placed == modelFromNamedNode_.end() ? glm::mat4(1.0f) : placed->second;
      if (auto light = convertLight(in, modelFromNode)) model_.lights.push_back({*light, name});
    }
  }

  ImportedModel& model() { return model_; }

 private:
  // Mesh meshIndex, used by node `nodeName` at modelFromNode, as a part (unless it has no
  // triangles). Throws InputError (fail) for a mesh index the scene lacks.
  void addPart(unsigned meshIndex, const std::string& nodeName, const glm::mat4& modelFromNode) {
    if (meshIndex >= scene_.mNumMeshes || scene_.mMeshes == nullptr ||
        scene_.mMeshes[meshIndex] == nullptr) {
      fail(
          fmt::format("node '{}' refers to mesh {} of {}", nodeName, meshIndex, scene_.mNumMeshes));
    }
    const aiMesh& in = *scene_.mMeshes[meshIndex];
    if ((in.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) return;  // points or lines only
    const std::string meshName = nameOf(in.mName);
    const std::string name = meshName.empty() ? nodeName : meshName;
    if (!meshes_[meshIndex]) meshes_[meshIndex] = convertMesh(in, name);
    referenced_[meshIndex] = true;
    if (meshes_[meshIndex]->indices.empty()) return;
    ImportedPart part;
    part.mesh = meshes_[meshIndex];
    part.name = name;
    part.worldFromObject = modelFromNode;
    const unsigned mat = in.mMaterialIndex;
    if (mat < scene_.mNumMaterials && scene_.mMaterials != nullptr &&
        scene_.mMaterials[mat] != nullptr) {
      if (!materialDone_[mat]) {
        materials_[mat] = convertMaterial(*scene_.mMaterials[mat]);
        materialDone_[mat] = true;
      }
      part.material = materials_[mat];
    }
    model_.parts.push_back(std::move(part));
  }

  const aiScene& scene_;
  ImportedModel model_;
  std::vector<std::shared_ptr<const Mesh>> meshes_;
  std::vector<bool> referenced_;
  std::vector<std::optional<Material>> materials_;
  std::vector<bool> materialDone_;
  std::unordered_map<std::string, glm::mat4> modelFromNamedNode_;
};

ImportedModel convertScene(const aiScene& scene) {
  SceneConverter converter(scene);
  converter.addParts();
  if (converter.model().parts.empty()) fail("no triangles in model");
  converter.addLights();
  return std::move(converter.model());
}

// --- what Assimp may read ---

// Assimp's file access, confined to the model's directory (after symbolic links) and to regular
// files within the size cap, read-only. Every refusal is kept, for the message.
class ConfinedIOSystem final : public Assimp::DefaultIOSystem {
 public:
  explicit ConfinedIOSystem(const std::filesystem::path& model) {
    std::error_code ec;
    dir_ =
        std::filesystem::weakly_canonical(std::filesystem::absolute(model, ec).parent_path(), ec);
  }

  bool Exists(const char* file) const override {
    return refusal(file).empty() && DefaultIOSystem::Exists(file);
  }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strpbrk(mode, "wa+") != nullptr) return nullptr;
    const std::string why = refusal(file);
    if (!why.empty()) {
      if (std::find(refused_.begin(), refused_.end(), why) == refused_.end()) {
        refused_.push_back(why);
      }
      return nullptr;
    }
    return DefaultIOSystem::Open(file, mode);
  }

  const std::vector<std::string>& refused() const { return refused_; }

 private:
  // Why `file` may not be read ("" if it may); a file that does not exist may be looked for.
  std::string refusal(const char* file) const {
    std::error_code ec;
    const std::filesystem::path path(file);
    if (!std::filesystem::exists(path, ec)) return "";
    const std::filesystem::path real = std::filesystem::weakly_canonical(path, ec);
    const std::filesystem::path rel = real.lexically_relative(dir_);
    if (ec || rel.empty() || *rel.begin() == "..") {
      return fmt::format(
          "\"{}\", outside the model's directory {} (a model may read only "
          "files in its own directory and below)",
          file, dir_.string());
    }
    try {
      requireRegularFile(path, kMaxModelFileBytes, "file");
    } catch (const InputError& e) {
      return fmt::format("\"{}\": {}", file, e.message());
    }
    return "";
  }

  std::filesystem::path dir_;
  std::vector<std::string> refused_;
};

// Assimp's log, kept while a model is read: the OBJ reader reports a missing material library
// or material only there, and carries on with Assimp's default grey.
class CapturingLogger final : public Assimp::Logger {
 public:
  explicit CapturingLogger(std::vector<std::string>& lines) : lines_(lines) {}
  bool attachStream(Assimp::LogStream*, unsigned) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char* message) override { lines_.emplace_back(message); }
  void OnError(const char* message) override { lines_.emplace_back(message); }
  std::vector<std::string>& lines_;
};

// The 1-based line of `path` (an OBJ) where `usemtl name` first appears; 0 if none does.
int usemtlLine(const std::filesystem::path& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::string_view v(line);
    while (!v.empty() && (v.back() == '\r' || v.back() == ' ' || v.back() == '\t'))
      v.remove_suffix(1);
    v.remove_prefix(std::min(v.find_first_not_of(" \t"), v.size()));
    if (!v.starts_with("usemtl")) continue;
    v.remove_prefix(6);
    v.remove_prefix(std::min(v.find_first_not_of(" \t"), v.size()));
    if (v == name) return n;
  }
  return 0;
}

// The warnings of ImportedModel::warnings from Assimp's log lines (Assimp 5.2.5's OBJ reader:
// "OBJ: Unable to locate material file X", then "... fallback material file Y" when the
// fallback <model>.mtl is missing too; "OBJ: failed to locate material X, creating new
// material").
std::vector<std::string> warningsFrom(const std::vector<std::string>& log,
                                      const std::filesystem::path& path) {
  const std::string file = path.string();
  std::vector<std::string> out;
  std::string library;
  // A missing library's materials are all missing: its warning stands for theirs.
  const bool libraryMissing = std::any_of(log.begin(), log.end(), [](const std::string& l) {
    return l.starts_with("OBJ: Unable to locate fallback material file");
  });
  for (const std::string& line : log) {
    const std::string_view l(line);
    constexpr std::string_view kLibrary = "OBJ: Unable to locate material file ";
    constexpr std::string_view kFallback = "OBJ: Unable to locate fallback material file";
    constexpr std::string_view kMaterial = "OBJ: failed to locate material ";
    constexpr std::string_view kMaterialEnd = ", creating new material";
    if (l.starts_with(kLibrary)) {
      library = line.substr(kLibrary.size());
    } else if (l.starts_with(kFallback)) {
      out.push_back(
          fmt::format("{}: material library \"{}\" not found: its materials are "
                      "Assimp's default grey",
                      file, library));
    } else if (!libraryMissing && l.starts_with(kMaterial) && l.ends_with(kMaterialEnd)) {
      const std::string name(
          l.substr(kMaterial.size(), l.size() - kMaterial.size() - kMaterialEnd.size()));
      const int at = usemtlLine(path, name);
      out.push_back(
          fmt::format("{}{}: usemtl \"{}\" names no material of the model's material "
                      "libraries: its faces are Assimp's default grey",
                      file, at > 0 ? fmt::format(":{}", at) : "", name));
    }
  }
  return out;
}

// Assimp reading the file, then the conversion: importModel's work, in whichever process.
ImportedModel importHere(const std::filesystem::path& path) {
  const std::string file = path.string();
  Assimp::Importer importer;
  auto* io = new ConfinedIOSystem(path);
  importer.SetIOHandler(io);  // the importer owns it
  std::vector<std::string> log;
  const bool capture = Assimp::DefaultLogger::isNullLogger();
  if (capture) {
    Assimp::DefaultLogger::set(new CapturingLogger(log));
    Assimp::DefaultLogger::get()->setLogSeverity(Assimp::Logger::NORMAL);
  }
  // aiProcess_SortByPType splits meshes by primitive type; convertScene skips the point and line
  // meshes. (Assimp's AI_CONFIG_PP_SBP_REMOVE would drop them but then fails a model that had
  // nothing else with "No meshes remaining" rather than saying there are no triangles.)
  // aiProcess_GenSmoothNormals leaves meshes that have normals alone.
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(file, flags);
  if (capture) Assimp::DefaultLogger::set(nullptr);  // deletes the CapturingLogger
  if (scene == nullptr) {
    std::string message = importer.GetErrorString();
    if (!io->refused().empty()) {
      throw InputError(file, 0, 0, fmt::format("it refers to {}", io->refused().front()));
    }
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ext == ".gltf" && message.starts_with("No suitable reader found")) {
      // Assimp's glTF reader turns a JSON syntax error into "not a glTF file"; say where it is.
      try {
        parseJson(readRegularFile(path, kMaxModelFileBytes, "model file"), file);
      } catch (const InputError& e) {
        throw InputError(file, e.line(), e.column(),
                         "not valid JSON, so not a glTF file: " + e.message());
      }
    }
    if (message == "std::bad_alloc") {
      message =
          "out of memory importing the model (Assimp: std::bad_alloc; the file may claim "
          "more data than it holds)";
    }
    if (message.empty()) message = "cannot read model file";
    throw InputError(file, 0, 0, message);
  }
  try {
    ImportedModel model = convertScene(*scene);
    model.warnings = warningsFrom(log, path);
    for (const std::string& why : io->refused()) {
      model.warnings.push_back(fmt::format("{}: did not read {}", file, why));
    }
    return model;
  } catch (const ModelError& e) {
    throw InputError(file, 0, 0, e.message);
  } catch (const std::bad_alloc&) {
    throw InputError(file, 0, 0, "out of memory converting the model");
  }
}

// --- the model over a pipe ---
//
// The child sends the ImportedModel as bytes: it is a fork of the same program, so plain
// structs (Light, Material, glm types) go as their bytes. The parent checks every length.

static_assert(std::is_trivially_copyable_v<Light> && std::is_trivially_copyable_v<Material> &&
              std::is_trivially_copyable_v<glm::mat4>);

class Writer {
 public:
  template <class T>
  void raw(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void size(std::size_t n) { raw(static_cast<std::uint64_t>(n)); }
  void text(const std::string& s) {
    size(s.size());
    out_ += s;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    size(v.size());
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  T raw() {
    T v;
    std::memcpy(static_cast<void*>(&v), take(sizeof v), sizeof v);
    return v;
  }
  std::size_t size() {
    const auto n = raw<std::uint64_t>();
    if (n > in_.size()) throw ModelError{"the importer's answer is cut short"};
    return static_cast<std::size_t>(n);
  }
  std::string text() {
    const std::size_t n = size();
    return std::string(take(n), n);
  }
  template <class T>
  std::vector<T> vec() {
    const std::size_t n = size();
    if (n > in_.size() / sizeof(T)) throw ModelError{"the importer's answer is cut short"};
    std::vector<T> v(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  bool done() const { return in_.empty(); }

 private:
  const char* take(std::size_t n) {
    if (n > in_.size()) throw ModelError{"the importer's answer is cut short"};
    const char* p = in_.data();
    in_.remove_prefix(n);
    return p;
  }
  std::string_view in_;
};

enum Answer : std::uint8_t { kModel = 1, kError = 2 };

std::string encode(const ImportedModel& model) {
  Writer w;
  w.raw(kModel);
  std::vector<const Mesh*> meshes;
  for (const ImportedPart& part : model.parts) {
    if (std::find(meshes.begin(), meshes.end(), part.mesh.get()) == meshes.end()) {
      meshes.push_back(part.mesh.get());
    }
  }
  w.size(meshes.size());
  for (const Mesh* m : meshes) {
    w.vec(m->positions);
    w.vec(m->normals);
    w.vec(m->texcoords);
    w.vec(m->colors);
    w.vec(m->indices);
  }
  w.size(model.parts.size());
  for (const ImportedPart& part : model.parts) {
    w.size(static_cast<std::size_t>(std::find(meshes.begin(), meshes.end(), part.mesh.get()) -
                                    meshes.begin()));
    w.raw(static_cast<std::uint8_t>(part.material.has_value()));
    if (part.material) w.raw(*part.material);
    w.text(part.name);
    w.raw(part.worldFromObject);
  }
  w.size(model.lights.size());
  for (const ImportedLight& l : model.lights) {
    w.raw(l.light);
    w.text(l.name);
  }
  w.size(model.warnings.size());
  for (const std::string& s : model.warnings) w.text(s);
  return w.take();
}

std::string encodeError(const InputError& e) {
  Writer w;
  w.raw(kError);
  w.raw(static_cast<std::int32_t>(e.line()));
  w.raw(static_cast<std::int32_t>(e.column()));
  w.text(e.message());
  return w.take();
}

// The model the child sent, or the InputError it sent, thrown.
ImportedModel decode(std::string_view bytes, const std::string& file) {
  Reader r(bytes);
  const auto answer = r.raw<std::uint8_t>();
  if (answer == kError) {
    const auto line = r.raw<std::int32_t>();
    const auto column = r.raw<std::int32_t>();
    throw InputError(file, line, column, r.text());
  }
  if (answer != kModel) throw ModelError{"the importer's answer is not a model"};
  ImportedModel model;
  std::vector<std::shared_ptr<const Mesh>> meshes(r.size());
  for (auto& m : meshes) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = r.vec<glm::vec3>();
    mesh->normals = r.vec<glm::vec3>();
    mesh->texcoords = r.vec<glm::vec2>();
    mesh->colors = r.vec<glm::vec4>();
    mesh->indices = r.vec<std::uint32_t>();
    m = std::move(mesh);
  }
  model.parts.resize(r.size());
  for (ImportedPart& part : model.parts) {
    const std::size_t mesh = r.size();
    if (mesh >= meshes.size()) throw ModelError{"the importer's answer names a missing mesh"};
    part.mesh = meshes[mesh];
    if (r.raw<std::uint8_t>() != 0) part.material = r.raw<Material>();
    part.name = r.text();
    part.worldFromObject = r.raw<glm::mat4>();
  }
  model.lights.resize(r.size());
  for (ImportedLight& l : model.lights) {
    l.light = r.raw<Light>();
    l.name = r.text();
  }
  model.warnings.resize(r.size());
  for (std::string& s : model.warnings) s = r.text();
  if (!r.done()) throw ModelError{"the importer's answer has bytes left over"};
  return model;
}

}  // namespace

ImportedModel importModel(const std::filesystem::path& path, double timeLimitSeconds) {
  const std::string file = path.string();
  requireRegularFile(path, kMaxModelFileBytes, "model file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) {
      throw InputError(file, 0, 0, fmt::format("cannot open model file: {}", std::strerror(errno)));
    }
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (const auto problem = plyHeaderProblem(probe, ec ? 0 : size)) {
      throw InputError(file, 0, 0, *problem);
    }
  }
  if (timeLimitSeconds <= 0.0) return importHere(path);

  const ChildOutcome outcome = runInChild(
      [&] {
        try {
          return encode(importHere(path));
        } catch (const InputError& e) {
          return encodeError(e);
        } catch (const std::bad_alloc&) {
          return encodeError(InputError(file, 0, 0, "out of memory importing the model"));
        } catch (const std::exception& e) {
          return encodeError(InputError(file, 0, 0, e.what()));
        }
      },
      timeLimitSeconds);
  switch (outcome.status) {
    case ChildOutcome::Status::TimedOut:
      throw InputError(file, 0, 0,
                       fmt::format("importing the model took longer than {:g} s (the limit); it "
                                   "was stopped",
                                   timeLimitSeconds));
    case ChildOutcome::Status::Crashed:
      throw InputError(file, 0, 0,
                       fmt::format("the importer crashed reading the model ({})", outcome.why));
    case ChildOutcome::Status::Finished:
      break;
  }
  try {
    return decode(outcome.output, file);
  } catch (const ModelError& e) {
    throw InputError(file, 0, 0, e.message);
  }
}

}  // namespace lightlab
