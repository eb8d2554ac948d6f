// glutSolidTeapot as freeglut 3.x builds it (fg_teapot.c): GLUT's 10 input patches over 127
// control points (the rim, body, lid and bottom rotated into four quadrants, handle and spout
// mirrored across the x-y plane: 32 patches), each evaluated on an 8 × 8 grid in float with
// freeglut's operation order, normals from the two tangents (the lid top and bottom centre rows
// fixed to ±y), drawn as two triangles per grid square.
#include "lightlab/gl/glut_teapot.h"

#include <cmath>

namespace lightlab::gl {

namespace {

constexpr int kSolidSubdivisions = 8;  // GLUT_SOLID_N_SUBDIV
constexpr int kWireSubdivisions = 10;  // GLUT_WIRE_N_SUBDIV
constexpr int kMaxSubdivisions = 10;
constexpr float kZOffset = 1.575f;

// The teapot's control points (x, y, z), z up, one quadrant (y ≤ 0) where rotated.
constexpr float kControlPoints[127][3] = {
    {0.2f, 0.0f, 2.7f},           {0.2f, -0.112f, 2.7f},        {0.112f, -0.2f, 2.7f},
    {0.0f, -0.2f, 2.7f},          {1.3375f, 0.0f, 2.53125f},    {1.3375f, -0.749f, 2.53125f},
    {0.749f, -1.3375f, 2.53125f}, {0.0f, -1.3375f, 2.53125f},   {1.4375f, 0.0f, 2.53125f},
    {1.4375f, -0.805f, 2.53125f}, {0.805f, -1.4375f, 2.53125f}, {0.0f, -1.4375f, 2.53125f},
    {1.5f, 0.0f, 2.4f},           {1.5f, -0.84f, 2.4f},         {0.84f, -1.5f, 2.4f},
    {0.0f, -1.5f, 2.4f},          {1.75f, 0.0f, 1.875f},        {1.75f, -0.98f, 1.875f},
    {0.98f, -1.75f, 1.875f},      {0.0f, -1.75f, 1.875f},       {2.0f, 0.0f, 1.35f},
    {2.0f, -1.12f, 1.35f},        {1.12f, -2.0f, 1.35f},        {0.0f, -2.0f, 1.35f},
    {2.0f, 0.0f, 0.9f},           {2.0f, -1.12f, 0.9f},         {1.12f, -2.0f, 0.9f},
    {0.0f, -2.0f, 0.9f},          {-2.0f, 0.0f, 0.9f},          {2.0f, 0.0f, 0.45f},
    {2.0f, -1.12f, 0.45f},        {1.12f, -2.0f, 0.45f},        {0.0f, -2.0f, 0.45f},
    {1.5f, 0.0f, 0.225f},         {1.5f, -0.84f, 0.225f},       {0.84f, -1.5f, 0.225f},
    {0.0f, -1.5f, 0.225f},        {1.5f, 0.0f, 0.15f},          {1.5f, -0.84f, 0.15f},
    {0.84f, -1.5f, 0.15f},        {0.0f, -1.5f, 0.15f},         {-1.6f, 0.0f, 2.025f},
    {-1.6f, -0.3f, 2.025f},       {-1.5f, -0.3f, 2.25f},        {-1.5f, 0.0f, 2.25f},
    {-2.3f, 0.0f, 2.025f},        {-2.3f, -0.3f, 2.025f},       {-2.5f, -0.3f, 2.25f},
    {-2.5f, 0.0f, 2.25f},         {-2.7f, 0.0f, 2.025f},        {-2.7f, -0.3f, 2.025f},
    {-3.0f, -0.3f, 2.25f},        {-3.0f, 0.0f, 2.25f},         {-2.7f, 0.0f, 1.8f},
    {-2.7f, -0.3f, 1.8f},         {-3.0f, -0.3f, 1.8f},         {-3.0f, 0.0f, 1.8f},
    {-2.7f, 0.0f, 1.575f},        {-2.7f, -0.3f, 1.575f},       {-3.0f, -0.3f, 1.35f},
    {-3.0f, 0.0f, 1.35f},         {-2.5f, 0.0f, 1.125f},        {-2.5f, -0.3f, 1.125f},
    {-2.65f, -0.3f, 0.9375f},     {-2.65f, 0.0f, 0.9375f},      {-2.0f, -0.3f, 0.9f},
    {-1.9f, -0.3f, 0.6f},         {-1.9f, 0.0f, 0.6f},          {1.7f, 0.0f, 1.425f},
    {1.7f, -0.66f, 1.425f},       {1.7f, -0.66f, 0.6f},         {1.7f, 0.0f, 0.6f},
    {2.6f, 0.0f, 1.425f},         {2.6f, -0.66f, 1.425f},       {3.1f, -0.66f, 0.825f},
    {3.1f, 0.0f, 0.825f},         {2.3f, 0.0f, 2.1f},           {2.3f, -0.25f, 2.1f},
    {2.4f, -0.25f, 2.025f},       {2.4f, 0.0f, 2.025f},         {2.7f, 0.0f, 2.4f},
    {2.7f, -0.25f, 2.4f},         {3.3f, -0.25f, 2.4f},         {3.3f, 0.0f, 2.4f},
    {2.8f, 0.0f, 2.475f},         {2.8f, -0.25f, 2.475f},       {3.525f, -0.25f, 2.49375f},
    {3.525f, 0.0f, 2.49375f},     {2.9f, 0.0f, 2.475f},         {2.9f, -0.15f, 2.475f},
    {3.45f, -0.15f, 2.5125f},     {3.45f, 0.0f, 2.5125f},       {2.8f, 0.0f, 2.4f},
    {2.8f, -0.15f, 2.4f},         {3.2f, -0.15f, 2.4f},         {3.2f, 0.0f, 2.4f},
    {0.0f, 0.0f, 3.15f},          {0.8f, 0.0f, 3.15f},          {0.8f, -0.45f, 3.15f},
    {0.45f, -0.8f, 3.15f},        {0.0f, -0.8f, 3.15f},         {0.0f, 0.0f, 2.85f},
    {1.4f, 0.0f, 2.4f},           {1.4f, -0.784f, 2.4f},        {0.784f, -1.4f, 2.4f},
    {0.0f, -1.4f, 2.4f},          {0.4f, 0.0f, 2.55f},          {0.4f, -0.224f, 2.55f},
    {0.224f, -0.4f, 2.55f},       {0.0f, -0.4f, 2.55f},         {1.3f, 0.0f, 2.55f},
    {1.3f, -0.728f, 2.55f},       {0.728f, -1.3f, 2.55f},       {0.0f, -1.3f, 2.55f},
    {1.3f, 0.0f, 2.4f},           {1.3f, -0.728f, 2.4f},        {0.728f, -1.3f, 2.4f},
    {0.0f, -1.3f, 2.4f},          {0.0f, 0.0f, 0.0f},           {1.425f, -0.798f, 0.0f},
    {1.5f, 0.0f, 0.075f},         {1.425f, 0.0f, 0.0f},         {0.798f, -1.425f, 0.0f},
    {0.0f, -1.5f, 0.075f},        {0.0f, -1.425f, 0.0f},        {1.5f, -0.84f, 0.075f},
    {0.84f, -1.5f, 0.075f},
};

// Per input patch, 16 control-point indices, row-major 4 × 4.
constexpr int kPatches[10][16] = {
    {102, 103, 104, 105, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},    // rim
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27},  // body
    {24, 25, 26, 27, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40},
    {96, 96, 96, 96, 97, 98, 99, 100, 101, 101, 101, 101, 0, 1, 2, 3},  // lid
    {0, 1, 2, 3, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117},
    {118, 118, 118, 118, 124, 122, 119, 121, 123, 126, 125, 120, 40, 39, 38, 37},  // bottom
    {41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56},              // handle
    {53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 28, 65, 66, 67},
    {68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83},  // spout
    {80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95},
};

/// The cubic Bernstein polynomial i at x and its derivative (fg_teapot.c's bernstein3).
void bernstein3(int i, float x, float& r0, float& r1) {
  const float invx = 1.0f - x;
  float temp;
  switch (i) {
    case 0:
      temp = invx * invx;
      r0 = invx * temp;
      r1 = -3 * temp;
      break;
    case 1:
      temp = invx * invx;
      r0 = 3 * x * temp;
      r1 = 3 * temp - 6 * x * invx;
      break;
    case 2:
      temp = x * x;
      r0 = 3 * temp * invx;
      r1 = 6 * x * invx - 3 * temp;
      break;
    default:
      temp = x * x;
      r0 = x * temp;
      r1 = 3 * temp;
      break;
  }
}

/// Copies patch values [first, first + n) to the 3 rotated quadrants (flag 4) or to one mirrored
/// copy with reversed rows (flag 2), appending them (fg_teapot.c's rotOrReflect).
void rotOrReflect(int flag, std::vector<glm::vec3>& v, std::size_t first, int kSubdivisions) {
  const auto n = static_cast<std::size_t>(kSubdivisions * kSubdivisions);
  if (flag == 4) {
    for (int q = 1; q < 4; ++q) {
      for (std::size_t k = 0; k < n; ++k) {
        const glm::vec3 p = v[first + k];
        v.push_back(q == 1   ? glm::vec3(p.z, p.y, -p.x)
                    : q == 2 ? glm::vec3(-p.x, p.y, -p.z)
                             : glm::vec3(-p.z, p.y, p.x));
      }
    }
  } else {
    for (int u = 0; u < kSubdivisions; ++u) {
      const std::size_t row =
          first + static_cast<std::size_t>(kSubdivisions - u - 1) * kSubdivisions;
      for (std::size_t c = 0; c < static_cast<std::size_t>(kSubdivisions); ++c) {
        const glm::vec3 p = v[row + c];
        v.push_back({p.x, p.y, -p.z});
      }
    }
  }
}

}  // namespace

TeapotGeometry freeglutTeapot(float scale, bool wire) {
  const int kSubdivisions = wire ? kWireSubdivisions : kSolidSubdivisions;
  float bern0[kMaxSubdivisions][4], bern1[kMaxSubdivisions][4];
  for (int s = 0; s < kSubdivisions; ++s) {
    const float x = static_cast<float>(s) / (static_cast<float>(kSubdivisions) - 1.0f);
    for (int i = 0; i < 4; ++i) bernstein3(i, x, bern0[s][i], bern1[s][i]);
  }
  TeapotGeometry g;
  for (int p = 0; p < 10; ++p) {
    const int flag = p < 6 ? 4 : 2;
    const int normalFix = p == 3 ? 1 : p == 5 ? 2 : 0;
    // GLUT's 270° rotation about x, 0.5 scale and z offset, folded into the control points.
    float cp[4][4][3];
    for (int i = 0; i < 16; ++i) {
      const float* c = kControlPoints[kPatches[p][i]];
      cp[i / 4][i % 4][0] = c[0] * scale / 2.0f;
      cp[i / 4][i % 4][1] = (c[2] - kZOffset) * scale / 2.0f;
      cp[i / 4][i % 4][2] = -c[1] * scale / 2.0f;
    }
    const std::size_t first = g.positions.size();
    for (int u = 0; u < kSubdivisions; ++u) {
      for (int v = 0; v < kSubdivisions; ++v) {
        float vert[3] = {0, 0, 0}, tan1[3] = {0, 0, 0}, tan2[3] = {0, 0, 0};
        for (int i = 0; i <= 3; ++i) {
          float v0[3] = {0, 0, 0}, v1[3] = {0, 0, 0};
          for (int j = 0; j <= 3; ++j) {
            for (int k = 0; k < 3; ++k) {
              v0[k] += bern0[v][j] * cp[i][j][k];
              v1[k] += bern1[v][j] * cp[i][j][k];
            }
          }
          for (int k = 0; k < 3; ++k) {
            vert[k] += bern0[u][i] * v0[k];
            tan1[k] += bern0[u][i] * v1[k];
            tan2[k] += bern1[u][i] * v0[k];
          }
        }
        glm::vec3 n(tan1[1] * tan2[2] - tan1[2] * tan2[1], tan1[2] * tan2[0] - tan1[0] * tan2[2],
                    tan1[0] * tan2[1] - tan1[1] * tan2[0]);
        const auto len =
            static_cast<float>(std::sqrt(static_cast<double>(n.x * n.x + n.y * n.y + n.z * n.z)));
        n /= len;
        // The lid's top and the bottom's centre collapse their first row: fixed normals.
        if (normalFix != 0 && u == 0) n = glm::vec3(0.0f, normalFix == 1 ? 1.0f : -1.0f, 0.0f);
        g.positions.push_back({vert[0], vert[1], vert[2]});
        g.normals.push_back(n);
      }
    }
    rotOrReflect(flag, g.positions, first, kSubdivisions);
    rotOrReflect(flag, g.normals, first, kSubdivisions);
  }
  const auto n = static_cast<std::uint32_t>(kSubdivisions);
  const std::size_t patches = g.positions.size() / (n * n);
  if (wire) {
    // Line strips of n vertices: every patch's columns (along u), then every patch's rows.
    for (std::size_t p = 0; p < patches; ++p) {
      const auto base = static_cast<std::uint32_t>(p * n * n);
      for (std::uint32_t c = 0; c < n; ++c) {
        for (std::uint32_t r = 0; r < n; ++r) g.indices.push_back(base + r * n + c);
      }
    }
    for (std::size_t p = 0; p < patches; ++p) {
      const auto base = static_cast<std::uint32_t>(p * n * n);
      for (std::uint32_t i = 0; i < n * n; ++i) g.indices.push_back(base + i);
    }
    return g;
  }
  for (std::size_t p = 0; p < patches; ++p) {
    for (int r = 0; r < kSubdivisions; ++r) {
      for (int c = 0; c < kSubdivisions; ++c) {
        g.texcoords.push_back({static_cast<float>(r) / (static_cast<float>(kSubdivisions) - 1.0f),
                               static_cast<float>(c) / (static_cast<float>(kSubdivisions) - 1.0f)});
      }
    }
    const auto base = static_cast<std::uint32_t>(p * n * n);
    for (std::uint32_t r = 0; r + 1 < n; ++r) {
      for (std::uint32_t c = 0; c + 1 < n; ++c) {
        const std::uint32_t row1 = base + r * n + c, row2 = row1 + n;
        g.indices.insert(g.indices.end(), {row1, row2, row2 + 1, row1, row2 + 1, row1 + 1});
      }
    }
  }
  return g;
}

}  // namespace lightlab::gl
