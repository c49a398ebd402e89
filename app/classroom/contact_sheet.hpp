// A contact sheet: frames in a grid, each with a label under it, and a
// title line above, as one image (the slides' depth sequence, `whitted sheet`).
#pragma once

#include <string>
#include <vector>

#include "core/image.hpp"

namespace whitted::classroom {

struct LabelledFrame {
    std::string label;
    Image image;
};

// Loads the OpenImageIO plugin the labels need (core/image_plugin.hpp), so
// that a missing plugin is reported before the frames are rendered. Throws
// EnvironmentError naming the fix.
void require_label_plugin();

// All frames must have the same size. Throws EnvironmentError when no font
// can be found for the labels (Debian: fonts-dejavu-core).
Image contact_sheet(const std::vector<LabelledFrame>& frames, int columns, const std::string& title);

}  // namespace whitted::classroom
