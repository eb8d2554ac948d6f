// The capabilities (GL 2.1 §2.9, tables 6.6–6.21): one table of every switch — how to read it and
// how glEnable/glDisable set it — that glEnable, glDisable, glIsEnabled and glGet's boolean
// rows all read, as Mesa's main/enable.c and get.c describe the same state.
#include <algorithm>

#include "lightlab/gl/context.h"
#include "lightlab/gl/glext_lightlab.h"

namespace lightlab::gl {

const std::vector<CapabilityEntry>& Context::capabilityTable() {
  using C = const Context&;
  static const std::vector<CapabilityEntry> table = [] {
    const auto clientSet = [](Context& c, GLenum cap, bool on) { c.clientState(cap, on); };
    std::vector<CapabilityEntry> t = {
        {GL_LIGHTING, [](C c, GLenum) { return c.lighting_.enabled; },
         [](Context& c, GLenum, bool on) { c.lighting_.enabled = on; }},
        {GL_COLOR_MATERIAL,
         [](C c, GLenum) { return c.lighting_.state.get().colorMaterial.enabled; },
         [](Context& c, GLenum, bool on) {
           c.lighting_.state.edit().colorMaterial.enabled = on;
           c.applyColorMaterial();
         }},
        {GL_NORMALIZE, [](C c, GLenum) { return c.transform_.normalize; },
         [](Context& c, GLenum, bool on) {
           c.transform_.normalize = on;
           c.transform_.normalTransformDirty = true;
         }},
        {GL_RESCALE_NORMAL, [](C c, GLenum) { return c.transform_.rescaleNormal; },
         [](Context& c, GLenum, bool on) {
           c.transform_.rescaleNormal = on;
           c.transform_.normalTransformDirty = true;
         }},
        {GL_DEPTH_TEST, [](C c, GLenum) { return c.raster_.depthTest; },
         [](Context& c, GLenum, bool on) { c.raster_.depthTest = on; }},
        {GL_CULL_FACE, [](C c, GLenum) { return c.raster_.cullFace; },
         [](Context& c, GLenum, bool on) { c.raster_.cullFace = on; }},
        {GL_TEXTURE_2D, [](C c, GLenum) { return c.texturing_.enabled2D; },
         [](Context& c, GLenum, bool on) { c.texturing_.enabled2D = on; }},
        {GL_FOG, [](C c, GLenum) { return c.fog.enabled; },
         [](Context& c, GLenum, bool on) { c.fog.enabled = on; }},
        {GL_TEXTURE_1D, [](C c, GLenum) { return c.texturing_.enabled1D; },
         [](Context& c, GLenum, bool on) { c.texturing_.enabled1D = on; }},
        {GL_SCISSOR_TEST, [](C c, GLenum) { return c.raster_.scissorTest; },
         [](Context& c, GLenum, bool on) { c.raster_.scissorTest = on; }},
        // Polygon offset and stipple (context_polygon.cpp).
        {GL_POLYGON_OFFSET_FILL, [](C c, GLenum) { return c.polygon_.offsetFill; },
         [](Context& c, GLenum, bool on) { c.polygon_.offsetFill = on; }},
        {GL_POLYGON_OFFSET_LINE, [](C c, GLenum) { return c.polygon_.offsetLine; },
         [](Context& c, GLenum, bool on) { c.polygon_.offsetLine = on; }},
        {GL_POLYGON_OFFSET_POINT, [](C c, GLenum) { return c.polygon_.offsetPoint; },
         [](Context& c, GLenum, bool on) { c.polygon_.offsetPoint = on; }},
        {GL_POLYGON_STIPPLE, [](C c, GLenum) { return c.polygon_.stippleEnabled; },
         [](Context& c, GLenum, bool on) { c.polygon_.stippleEnabled = on; }},
        // lightlab's: shadow maps for the lit triangles; disabling draws what was recorded.
        {GL_SHADOWS_LIGHTLAB, [](C c, GLenum) { return c.shadows_.enabled; },
         [](Context& c, GLenum, bool on) {
           if (!on) c.drawShadowed();
           c.shadows_.enabled = on;
         }},
        // The client arrays: glEnableClientState's (context_vertex.cpp), read here; glEnable
        // sets them too, as in Mesa's compatibility context.
        {GL_VERTEX_ARRAY, [](C c, GLenum) { return c.client_.vertex.enabled; }, clientSet},
        {GL_NORMAL_ARRAY, [](C c, GLenum) { return c.client_.normal.enabled; }, clientSet},
        {GL_COLOR_ARRAY, [](C c, GLenum) { return c.client_.color.enabled; }, clientSet},
        {GL_TEXTURE_COORD_ARRAY, [](C c, GLenum) { return c.client_.texcoord.enabled; }, clientSet},
    };
    for (int i = 0; i < kMaxLights; ++i) {
      t.push_back({static_cast<GLenum>(GL_LIGHT0 + i),
                   [](C c, GLenum cap) {
                     return c.lighting_.state.get().lights[cap - GL_LIGHT0].enabled();
                   },
                   [](Context& c, GLenum cap, bool on) {
                     c.lighting_.state.edit().lights[cap - GL_LIGHT0].setEnabled(on);
                   }});
    }
    fragmentCapabilities(t);
    smallCapabilities(t);
    for (const CapabilityEntry& e : evalCapabilities()) t.push_back(e);
    for (const CapabilityEntry& e : clipCapabilities()) t.push_back(e);
    for (const CapabilityEntry& e : LineAttrib::capabilities()) t.push_back(e);
    for (GLenum cap : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q}) {
      t.push_back({cap,
                   [](C c, GLenum k) { return c.texturing_.gen[k - GL_TEXTURE_GEN_S].enabled; },
                   [](Context& c, GLenum k, bool on) {
                     c.texturing_.gen[k - GL_TEXTURE_GEN_S].enabled = on;
                   }});
    }
    for (GLenum cap : kInertCaps) {
      t.push_back({cap, [](C c, GLenum k) { return c.inertCaps_.at(k); },
                   [](Context& c, GLenum k, bool on) { c.inertCaps_[k] = on; }});
    }
    std::sort(t.begin(), t.end(),
              [](const CapabilityEntry& x, const CapabilityEntry& y) { return x.cap < y.cap; });
    return t;
  }();
  return table;
}

const CapabilityEntry* Context::findCapability(GLenum cap) {
  const std::vector<CapabilityEntry>& table = capabilityTable();
  const auto it = std::lower_bound(table.begin(), table.end(), cap,
                                   [](const CapabilityEntry& x, GLenum c) { return x.cap < c; });
  return it != table.end() && it->cap == cap ? &*it : nullptr;
}

void Context::enable(GLenum cap, bool on) {
  if (refuses()) return;
  const CapabilityEntry* entry = findCapability(cap);
  if (reject(entry == nullptr || entry->set == nullptr, GL_INVALID_ENUM)) return;
  entry->set(*this, cap, on);
}

bool Context::isEnabled(GLenum cap) {
  if (refuses()) return false;
  const CapabilityEntry* entry = findCapability(cap);
  if (reject(entry == nullptr, GL_INVALID_ENUM)) return false;
  return entry->get(*this, cap);
}

}  // namespace lightlab::gl
