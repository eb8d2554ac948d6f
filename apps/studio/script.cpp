#include "script.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "lightlab/scene/input_error.h"

namespace lightlab::studio {

std::vector<ScriptCommand> parseScript(std::string_view text, std::string_view fileName) {
  std::vector<ScriptCommand> out;
  int line = 1;
  std::size_t i = 0;
  while (i <= text.size()) {
    const std::size_t end = std::min(text.find('\n', i), text.size());
    const std::string_view row = text.substr(i, end - i);
    ScriptCommand cmd;
    cmd.line = line;
    std::size_t k = 0;
    while (k < row.size()) {
      const char c = row[k];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++k;
        continue;
      }
      if (c == '#') break;
      std::string token;
      if (c == '"') {
        const std::size_t close = row.find('"', k + 1);
        if (close == std::string_view::npos) {
          throw InputError(std::string(fileName), line, static_cast<int>(k) + 1,
                           "unterminated quote (expected a closing \")");
        }
        token = std::string(row.substr(k + 1, close - k - 1));
        k = close + 1;
      } else {
        while (k < row.size() && row[k] != ' ' && row[k] != '\t' && row[k] != '\r' &&
               row[k] != '#') {
          token += row[k++];
        }
      }
      cmd.tokens.push_back(std::move(token));
    }
    if (!cmd.tokens.empty()) out.push_back(std::move(cmd));
    if (end == text.size()) break;
    i = end + 1;
    ++line;
  }
  return out;
}

float scriptNumber(std::string_view command, const std::string& token) {
  float v = 0.0f;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("{}: \"{}\" is not a number", command, token));
  }
  return v;
}

int scriptInteger(std::string_view command, const std::string& token) {
  int v = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, v);
  if (ec != std::errc() || ptr != end) {
    throw std::invalid_argument(fmt::format("{}: \"{}\" is not an integer", command, token));
  }
  return v;
}

std::string scriptHelp() {
  return R"(Script commands (one per line; # starts a comment; "quotes" keep blanks):
  demo lights|positioning|shading|global|interreflection  switch to a demo
  renderer gpu|cpu                    which renderer draws the views
  difference on|off                   show |CPU - GPU| x 16 instead of the picture
  set PATH VALUE...                   set a parameter as its widget does, e.g.
                                        set lights[0].diffuse 1 0 0 1
                                        set objects[0].front_material.shininess 64
                                        set shading phong
  preset front|back|both NAME         a material preset ("polished gold": quote names)
  shape NAME [KEY=VALUE...]           the model (lights demo, shading demo): torus, teapot,
                                        uvSphere, cube, planeGrid, ... with shape params
  model FILE                          load a model file as the lit model (lights demo)
  orbit YAW PITCH DISTANCE            the view's orbit camera (degrees, degrees, units)
  space eye|world|object              positioning demo: where glLightfv(GL_POSITION) stands
  eye-angle DEGREES                   positioning demo: move the eye around the scene
  object-angle DEGREES                positioning demo: turn the object
  look-at EX EY EZ CX CY CZ UX UY UZ  positioning demo: gluLookAt's eye, center and up
  tessellation N                      shading demo: slices of the sphere (stacks = N / 2)
  overlay wireframe|normals on|off    shading demo overlays
  scanline ROW                        shading demo: the row of the intensity plot
  show local|map|ray on|off           global demo: show or hide the local, shadow-mapped or
                                        ray-traced picture
  light X Y Z                         global demo: light 0's position (world space)
  optics mirror|glass KEY VALUE       global demo: reflectance|transmittance 0..1, ior 1..10,
                                        fresnel on|off of the mirror or the glass ball
  radiosity play|pause|restart|step N interreflection demo: progressive radiosity's shooting
                                        (step N: pause, then shoot N patches)
  wall left|right R G B               interreflection demo: a wall's reflectance, each 0..1
  frames N                            let N frames pass (default 1)
  screenshot view|window FILE [N]     write view N (default 0) or the whole window as PNG
  save-scene FILE [N]                 view N's scene (default 0) as a scene file (lightlab render)
  save-code FILE [N]                  view N's scene as an OpenGL C program (lightlab code)
  print PATH                          print a parameter's value to stdout
  echo WORDS...                       print the words to stdout (marks progress)
  locate PATH|view:ID                 print where a parameter's widget or a view was drawn
                                        in the last frame: PATH X Y W H (window pixels)
  reset                               the demo's defaults
  quit                                close the studio (exit status 0)
)";
}

}  // namespace lightlab::studio
