#include "sheet.h"

#include <algorithm>
#include <stdexcept>

#include "lightlab/image/text.h"

namespace lightlab::cli {

Image makeSheet(const std::vector<Panel>& panels, int columns, const std::string& title) {
  if (panels.empty()) throw std::invalid_argument("makeSheet: no panels");
  const int w = panels[0].image.width(), h = panels[0].image.height();
  const int gap = 8, captionHeight = 22, titleHeight = title.empty() ? 0 : 30;
  const int cols = std::max(1, std::min(columns, int(panels.size())));
  const int rows = (int(panels.size()) + cols - 1) / cols;
  const glm::u8vec4 background{24, 24, 28, 255}, text{235, 235, 235, 255};
  Image sheet(gap + cols * (w + gap), titleHeight + gap + rows * (h + captionHeight + gap),
              background);
  if (!title.empty()) drawText(sheet, gap, 6, title, 18.0f, text);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Image& p = panels[i].image;
    const int x0 = gap + int(i % std::size_t(cols)) * (w + gap);
    const int y0 = titleHeight + gap + int(i / std::size_t(cols)) * (h + captionHeight + gap);
    for (int y = 0; y < std::min(h, p.height()); ++y) {
      for (int x = 0; x < std::min(w, p.width()); ++x) {
        glm::u8vec4 c = p.at(x, y);
        // Composite over the background (renders may leave alpha 0 where nothing was drawn).
        for (int k = 0; k < 3; ++k) {
          c[k] = static_cast<std::uint8_t>((c[k] * c.a + background[k] * (255 - c.a) + 127) / 255);
        }
        c.a = 255;
        sheet.at(x0 + x, y0 + y) = c;
      }
    }
    const std::string& caption = panels[i].caption;
    const int tw = textWidth(caption, 14.0f);
    drawText(sheet, x0 + std::max(0, (w - tw) / 2), y0 + h + 3, caption, 14.0f, text);
  }
  return sheet;
}

}  // namespace lightlab::cli
