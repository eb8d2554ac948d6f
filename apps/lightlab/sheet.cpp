#include "sheet.h"

#include <algorithm>
#include <stdexcept>

#include "lightlab/image/text.h"

namespace lightlab::cli {
namespace {

constexpr int kGap = 8, kCaptionHeight = 22, kTitleHeight = 30;

int columnsFor(int count, int columns) {
  return std::max(1, std::min(columns, count));
}

int rowsFor(int count, int columns) {
  const int cols = columnsFor(count, columns);
  return (count + cols - 1) / cols;
}

}  // namespace

SheetSize sheetSize(int panelWidth, int panelHeight, int count, int columns, bool title) {
  const long cols = columnsFor(count, columns), rows = rowsFor(count, columns);
  return {kGap + cols * (panelWidth + kGap),
          (title ? kTitleHeight : 0) + kGap + rows * (panelHeight + kCaptionHeight + kGap)};
}

SheetSize largestPanel(int count, int columns, bool title) {
  const long cols = columnsFor(count, columns), rows = rowsFor(count, columns);
  return {(Image::kMaxSize - kGap) / cols - kGap,
          (Image::kMaxSize - (title ? kTitleHeight : 0) - kGap) / rows - kCaptionHeight - kGap};
}

Image makeSheet(const std::vector<Panel>& panels, int columns, const std::string& title) {
  if (panels.empty()) throw std::invalid_argument("makeSheet: no panels");
  const int w = panels[0].image.width(), h = panels[0].image.height();
  const int cols = columnsFor(int(panels.size()), columns);
  const int titleHeight = title.empty() ? 0 : kTitleHeight;
  const glm::u8vec4 background{24, 24, 28, 255}, text{235, 235, 235, 255};
  const SheetSize size = sheetSize(w, h, int(panels.size()), columns, !title.empty());
  Image sheet(int(size.width), int(size.height), background);
  if (!title.empty()) drawText(sheet, kGap, 6, title, 18.0f, text);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Image& p = panels[i].image;
    const int x0 = kGap + int(i % std::size_t(cols)) * (w + kGap);
    const int y0 = titleHeight + kGap + int(i / std::size_t(cols)) * (h + kCaptionHeight + kGap);
    for (int y = 0; y < std::min(h, p.height()); ++y) {
      for (int x = 0; x < std::min(w, p.width()); ++x) sheet.at(x0 + x, y0 + y) = p.at(x, y);
    }
    const std::string& caption = panels[i].caption;
    const int tw = textWidth(caption, 14.0f);
    drawText(sheet, x0 + std::max(0, (w - tw) / 2), y0 + h + 3, caption, 14.0f, text);
  }
  return sheet;
}

}  // namespace lightlab::cli
