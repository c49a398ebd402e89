// The citations of the checker's rules (exercises.json "told"): each rule a
// view or probe case tests is a sentence the student was told, in the
// stub's header or in exercises.md's section for the exercise, and the same
// in exercises.ca.md. This part finds those texts and says which citations
// they do not hold (tests/exercise_citations_test.cpp, `check --list N`).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "exercise_manifest.hpp"

namespace whitted::classroom {

// Markdown backticks removed and every run of whitespace, line breaks
// included, made one space; no other change (a citation is verbatim).
std::string normalise_citation(std::string_view text);

// The stub's header: its comment lines before the "your code" marker, each
// without its leading "//". Throws InputError when the file cannot be read
// or has no marker.
std::string stub_header(const std::filesystem::path& stub, Inputs& inputs);

// Section N of a guide ("## N. ..." up to the next "## "). Throws
// InputError when the file cannot be read or has no such section.
std::string guide_section(const std::filesystem::path& guide, int number, Inputs& inputs);

// Everything wrong with the exercises' citations, one line each ("exercise
// 3, rule segment: its \"en\" text is not in ..."): an exercise without
// rules, a view or probe case that cites none, an "en" text found in neither
// the stub's header nor the guide's section, a "ca" text not in the Catalan
// guide's section. Empty when every citation holds.
std::vector<std::string> citation_problems(const std::vector<Exercise>& exercises, const std::filesystem::path& guide,
                                           const std::filesystem::path& catalan_guide, Inputs& inputs);

}  // namespace whitted::classroom
