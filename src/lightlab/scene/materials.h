// Material presets: the 29 classic OpenGL materials (brass, gold, jade, the plastics and rubbers
// of Kilgard's teapots.c, ...) from data/materials.csv, embedded in the binary at configure time.
// In: a name as a user types it. Out: a lightlab::Material with the table's ambient, diffuse,
// specular and shininess (emission stays OpenGL's default, black).
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "lightlab/lighting/material.h"

namespace lightlab {

struct MaterialPreset {
  std::string name;    ///< lower case, words separated by single spaces: "polished bronze"
  Material material;   ///< ambient, diffuse, specular RGBA and shininess as in the table
  std::string source;  ///< where the numbers come from
};

/// Every preset, in the table's order. The shininess column of data/materials.csv is already the
/// GL_SHININESS exponent on OpenGL's [0, 128] scale (McReynolds & Blythe give it so; the
/// teapots.c rows were stored there as fraction × 128), so it is used as is.
std::span<const MaterialPreset> materialPresets();

/// The preset named `name`, compared case-insensitively with '_' and ' ' equivalent
/// ("Polished_Gold", "polished gold"); nullptr if there is none.
const MaterialPreset* findMaterialPreset(std::string_view name);

/// The preset names, for messages and suggestions.
std::span<const std::string_view> materialPresetNames();

}  // namespace lightlab
