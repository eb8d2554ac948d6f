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

/// Lays `panels` (all the size of the first) out in rows of `columns`, captions under each,
/// `title` on top, on a dark background.
Image makeSheet(const std::vector<Panel>& panels, int columns, const std::string& title);

}  // namespace lightlab::cli
