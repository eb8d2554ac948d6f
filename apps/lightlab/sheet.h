// Contact sheets for the teaching commands: panels of equal size in a grid, each with a caption
// below it, and a title line on top.
#pragma once

#include <string>
#include <vector>

#include "lightlab/image/image.h"

namespace lightlab::cli {

struct Panel {
  Image image;
  std::string caption;
};

/// The size of the sheet makeSheet makes of `count` panels of panelWidth × panelHeight in rows
/// of `columns`, with a title line or not (may exceed Image::kMaxSize: check before rendering).
struct SheetSize {
  long width = 0, height = 0;
};
SheetSize sheetSize(int panelWidth, int panelHeight, int count, int columns, bool title);

/// The largest panel width and height whose sheet (as sheetSize) fits in Image::kMaxSize.
SheetSize largestPanel(int count, int columns, bool title);

/// Lays `panels` (all the size of the first) out in rows of `columns`, captions under each,
/// `title` on top, on a dark opaque background. The panels' pixels are copied as they are, alpha
/// included (the output makes the picture opaque unless --alpha).
Image makeSheet(const std::vector<Panel>& panels, int columns, const std::string& title);

}  // namespace lightlab::cli
