// The report of `lightlab shade`: lightlab::explainShade's term-by-term breakdown of every
// query point of a LightingDocument, front side and (under two-sided lighting) back side. As
// aligned text for people, or as one JSON document for programs (key names are stable and
// listed in docs/scene-format.md).
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "lightlab/lighting/shade.h"
#include "lightlab/scene/lighting_json.h"

namespace lightlab::cli {

/// source: how the report names where the state came from (a path, or the built-in default).
/// visibility: each light's visibility from every point (shadows; empty: all visible), shown
/// per light (the text's "vis" column only when given).
std::string shadeReportText(const LightingDocument& doc, std::string_view source,
                            const LightVisibility& visibility = {});
nlohmann::json shadeReportJson(const LightingDocument& doc, std::string_view source,
                               const LightVisibility& visibility = {});

}  // namespace lightlab::cli
