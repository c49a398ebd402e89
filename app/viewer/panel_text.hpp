// Text in the panel that never runs past its right edge: wrapped, or cut
// with an ellipsis and the whole text in a tooltip; and a count of the
// items that did run past it (the tests assert none).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace whitted::viewer {

// Text wrapped at the panel's edge, at spaces only: ImGui's own wrapping
// also breaks after a '.' or a ',', which cut the inspector's numbers in two
// ("t = 3." / "743").
void wrapped(const std::string& text);
// The lines `text` wraps into at `width`, breaking only at spaces (a word
// wider than the line alone is cut where it must be), as `measure` sizes
// text. Pure, for the tests.
std::vector<std::string> wrap_lines(const std::string& text, float width, const std::function<float(const std::string&)>& measure);
// `text` cut to fit `width` (ImGui units) with "...", or whole if it fits.
std::string ellipsized(const std::string& text, float width);
// After an item drawn with ellipsized(text, width): the whole text as its tooltip when it was cut.
void tooltip_if_cut(const std::string& text, float width);
// One line of text, ellipsized to the room left, with a tooltip.
void fitted(const std::string& text);
// A full-width button whose label is ellipsized, with a tooltip.
bool wide_button(const std::string& label);
// A button half the row wide (the second of a row with `second`), ellipsized, with a tooltip.
bool half_button(const std::string& label, bool second);
// Puts the next item of `width` on the same line when it fits there.
void same_line_if_fits(float width);
// A checkbox's width with its label.
float checkbox_width(const char* label);

// Counts the last item when it ends past the window's content edge.
void check_fits();
int overflows();
void reset_overflows();

}  // namespace whitted::viewer
