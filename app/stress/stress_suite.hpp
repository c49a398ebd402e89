// The numerical stress suite (scenes/stress/suite.json): each case renders a
// hazardous scene with the GLSL tracer and measures it against the double-
// precision reference, with a bound that the robust shader holds and the
// textbook one (--naive) does not.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/input_file.hpp"
#include "gl/context.hpp"

namespace whitted::stress {

struct Case {
    std::string name;
    std::string kind;                 // "compare" or "depth-sweep"
    std::filesystem::path scene;      // what the shader renders
    std::filesystem::path truth;      // what the reference renders (default: scene)
    double bound = 0.0;               // compare: max share of pixels outside the 3x3 neighbourhood
                                      // depth-sweep: max levels a pixel may drop when depth grows
    std::string why;                  // what the case stresses
};

struct Outcome {
    std::string name;
    double bound = 0.0;
    double measured = 0.0;        // the quantity the bound applies to
    double strict = 0.0;          // share of pixels with a channel off by > 2 levels (compare)
    std::size_t bad_pixels = 0;   // pixels outside the neighbourhood / non-monotone pixels
    std::size_t nans = 0;         // NaN and infinite channels in the shader's image
    std::size_t truncated = 0;    // pixels whose ray tree the driver cut short
    bool pass = false;
    std::string note;
};

// Reads the manifest; paths in it are relative to it. Throws InputError.
std::vector<Case> load_suite(const std::filesystem::path& manifest, Inputs& inputs);

struct RunOptions {
    bool naive = false;                  // the textbook numerics instead of the robust ones
    std::filesystem::path image_dir;     // when set, writes <case>-gl.png, -ref.png, -diff.png there
};

// Reads the case's scenes and the shaders into `inputs`, which the images
// under options.image_dir may not replace.
Outcome run_case(const Case& c, const RunOptions& options, Inputs& inputs);

}  // namespace whitted::stress
