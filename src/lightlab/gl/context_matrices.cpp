// The transformation state (GL 2.1 §2.11, table 6.8): the modelview, projection and texture
// matrix stacks and the commands that multiply them, computed in float as Mesa's math/m_matrix.c
// does; the normal transform and projection · modelview are rebuilt lazily from them.
#include "lightlab/gl/context.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

namespace lightlab::gl {

std::vector<glm::mat4>& Context::currentStack() {
  return transform_.matrixMode == GL_PROJECTION ? transform_.projection
         : transform_.matrixMode == GL_TEXTURE  ? transform_.texture
                                                : transform_.modelview;
}

void Context::matrixChanged() {
  if (transform_.matrixMode == GL_MODELVIEW) transform_.normalTransformDirty = true;
  if (transform_.matrixMode != GL_TEXTURE) transform_.clipFromObjectDirty = true;
}

const NormalTransform& Context::normalTransform() {
  if (transform_.normalTransformDirty) {
    transform_.normalTransform =
        makeNormalTransform(modelview(), transform_.normalize, transform_.rescaleNormal);
    transform_.normalTransformDirty = false;
  }
  return transform_.normalTransform;
}

void Context::matrixMode(GLenum mode) {
  if (refuses(mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)) return;
  transform_.matrixMode = mode;
}

void Context::loadIdentity() {
  loadMatrix(glm::mat4(1.0f));
}

void Context::loadMatrix(const glm::mat4& m) {
  if (refuses()) return;
  currentStack().back() = m;
  matrixChanged();
}

void Context::multMatrix(const glm::mat4& m) {
  if (refuses()) return;
  glm::mat4& top = currentStack().back();
  top = top * m;
  matrixChanged();
}

void Context::pushMatrix() {
  if (refuses()) return;
  auto& stack = currentStack();
  const int depth = transform_.matrixMode == GL_PROJECTION ? kMaxProjectionDepth
                    : transform_.matrixMode == GL_TEXTURE  ? kMaxTextureDepth
                                                           : kMaxModelviewDepth;
  if (reject(static_cast<int>(stack.size()) >= depth, GL_STACK_OVERFLOW)) return;
  stack.push_back(stack.back());
}

void Context::popMatrix() {
  if (refuses()) return;
  auto& stack = currentStack();
  if (reject(stack.size() <= 1, GL_STACK_UNDERFLOW)) return;
  stack.pop_back();
  matrixChanged();
}

void Context::translate(float x, float y, float z) {
  if (refuses()) return;
  // glm::translate forms only the last column, m0·x + m1·y + m2·z + m3, as Mesa's
  // _math_matrix_translate does (same operations, same order).
  glm::mat4& top = currentStack().back();
  top = glm::translate(top, glm::vec3(x, y, z));
  matrixChanged();
}

void Context::scale(float x, float y, float z) {
  if (refuses()) return;
  glm::mat4& top = currentStack().back();
  top = glm::scale(top, glm::vec3(x, y, z));
  matrixChanged();
}

void Context::rotate(float degrees, float x, float y, float z) {
  if (refuses()) return;
  // Mesa's _math_matrix_rotate, in float: sin and cos of the angle converted to radians in
  // double, exact matrices for the coordinate axes, Rodrigues' formula otherwise (GL 2.1 §2.11.2).
  const double radians = static_cast<double>(degrees) * std::numbers::pi / 180.0;
  float s = std::sin(static_cast<float>(radians));
  const float c = std::cos(static_cast<float>(radians));
  glm::mat4 m(1.0f);  // m[column][row]
  if (x == 0.0f && y == 0.0f && z != 0.0f) {
    if (z < 0.0f) s = -s;
    m[0][0] = c;
    m[1][1] = c;
    m[1][0] = -s;
    m[0][1] = s;
  } else if (x == 0.0f && z == 0.0f && y != 0.0f) {
    if (y < 0.0f) s = -s;
    m[0][0] = c;
    m[2][2] = c;
    m[2][0] = s;
    m[0][2] = -s;
  } else if (y == 0.0f && z == 0.0f && x != 0.0f) {
    if (x < 0.0f) s = -s;
    m[1][1] = c;
    m[2][2] = c;
    m[2][1] = -s;
    m[1][2] = s;
  } else {
    const float mag = std::sqrt(x * x + y * y + z * z);
    if (mag <= 1.0e-4f) return;  // no rotation (Mesa leaves the matrix as it is)
    x /= mag;
    y /= mag;
    z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s, oneC = 1.0f - c;
    m[0][0] = (oneC * xx) + c;
    m[1][0] = (oneC * xy) - zs;
    m[2][0] = (oneC * zx) + ys;
    m[0][1] = (oneC * xy) + zs;
    m[1][1] = (oneC * yy) + c;
    m[2][1] = (oneC * yz) - xs;
    m[0][2] = (oneC * zx) - ys;
    m[1][2] = (oneC * yz) + xs;
    m[2][2] = (oneC * zz) + c;
  }
  glm::mat4& top = currentStack().back();
  top = top * m;
  matrixChanged();
}

void Context::frustum(double l, double r, double b, double t, double n, double f) {
  if (refuses(n <= 0.0 || f <= 0.0 || n == f || l == r || t == b, GL_INVALID_VALUE)) return;
  // Mesa's _math_matrix_frustum, in float (GL 2.1 eq. 2.4).
  const auto left = static_cast<float>(l), right = static_cast<float>(r);
  const auto bottom = static_cast<float>(b), top = static_cast<float>(t);
  const auto nearVal = static_cast<float>(n), farVal = static_cast<float>(f);
  glm::mat4 m(0.0f);
  m[0][0] = (2.0f * nearVal) / (right - left);
  m[1][1] = (2.0f * nearVal) / (top - bottom);
  m[2][0] = (right + left) / (right - left);
  m[2][1] = (top + bottom) / (top - bottom);
  m[2][2] = -(farVal + nearVal) / (farVal - nearVal);
  m[2][3] = -1.0f;
  m[3][2] = -(2.0f * farVal * nearVal) / (farVal - nearVal);
  multMatrix(m);
}

void Context::ortho(double l, double r, double b, double t, double n, double f) {
  if (refuses(l == r || b == t || n == f, GL_INVALID_VALUE)) return;
  // Mesa's _math_matrix_ortho, in float (GL 2.1 eq. 2.5).
  const auto left = static_cast<float>(l), right = static_cast<float>(r);
  const auto bottom = static_cast<float>(b), top = static_cast<float>(t);
  const auto nearVal = static_cast<float>(n), farVal = static_cast<float>(f);
  glm::mat4 m(1.0f);
  m[0][0] = 2.0f / (right - left);
  m[3][0] = -(right + left) / (right - left);
  m[1][1] = 2.0f / (top - bottom);
  m[3][1] = -(top + bottom) / (top - bottom);
  m[2][2] = -2.0f / (farVal - nearVal);
  m[3][2] = -(farVal + nearVal) / (farVal - nearVal);
  multMatrix(m);
}

}  // namespace lightlab::gl
