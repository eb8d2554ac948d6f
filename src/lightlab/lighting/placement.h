// Light placement, the lecture's light-positioning lesson: glLightfv(GL_POSITION) transforms by
// the modelview in force. Given before the view transform, a light moves with the eye; after it,
// it stays in the world; after the model transform, it rides with the object.
#pragma once

#include <glm/mat4x4.hpp>

#include "lightlab/lighting/light.h"

namespace lightlab {

enum class LightSpace { Eye, World, Object };

/// The modelview OpenGL would have in force: Eye → identity; World → viewFromWorld;
/// Object → viewFromWorld · worldFromObject.
glm::mat4 eyeFromLightSpace(LightSpace space, const glm::mat4& viewFromWorld,
                            const glm::mat4& worldFromObject = glm::mat4(1.0f));

/// Sets position and spot direction of `light`, both given in `space`.
void placeLight(Light& light, const glm::vec4& position, const glm::vec3& spotDirection,
                LightSpace space, const glm::mat4& viewFromWorld,
                const glm::mat4& worldFromObject = glm::mat4(1.0f));

}  // namespace lightlab
