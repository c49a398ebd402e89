// What the page of `whitted serve` needs to run an exercise in the browser:
// the student's stub, the tracer's library as GLSL ES 3.00 (generated here,
// at serve time, from shaders/: the same files with an ES header, never a
// second copy), and each view's uniform block, byte for byte what the host
// uploads for the view's program (docs/teaching.md, "A class in the browser").
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "classroom/exercise_manifest.hpp"

namespace whitted::serve {

// The first lines of every program the page compiles: #version 300 es and
// the precisions (GLSL ES has no default float precision in a fragment shader).
inline constexpr const char* kEsHeader =
    "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;";

// A view's program as the page builds it: specialised on the scene's
// structure as `whitted check` builds a student's (the counts and the
// features the scene uses at its depth), with `toggles` (the exercise's
// switches); nothing baked, the block read where it is used (no per-pixel
// copy), no sphere hierarchy (WebGL2 has no buffer textures). Its defines
// are the page's, which takes those of depth 0 or of a deeper one for its
// depth slider and sets MAX_DEPTH and SINGLE_SAMPLE from the slider and aa.
gl::ProgramFeatures web_features(const Scene& scene, const gl::Toggles& toggles);

struct WebExercise {
    nlohmann::json page;  // GET /api/exercises/N: everything but the panoramas' texels
    // Per view (by index), the panorama's texels as little-endian float32
    // RGB rows from the top; empty when the view has none.
    std::vector<std::string> panoramas;
};

struct WebCourse {
    nlohmann::json index;  // GET /api/exercises: number, name, title of each
    std::map<int, WebExercise> exercises;  // by number
    nlohmann::json scene_index;            // GET /api/info: the gallery's scenes
    std::map<std::string, WebExercise> scenes;  // seed, nested, courtyard: the tracer itself on the shipped scenes
    std::string vertex_shader;  // shaders/fullscreen.vert.glsl as ES
};

// Loads every exercise's stub, views and scenes, and the library (throws
// InputError / EnvironmentError as loading them does).
WebCourse build_web_course(const std::vector<classroom::Exercise>& exercises, Inputs& inputs);

// The library for the page: whitted.frag.glsl and every lib/*.glsl with their
// #includes resolved, each as { text, names, lines } (lines[k] = [file, line]
// of text line k + 1, names[file] the file's name): the page resolves a
// student's #include "whitted.frag.glsl" (or "lib/x.glsl") with them and
// maps a compiler message back to the student's line.
nlohmann::json web_library(Inputs& inputs);

}  // namespace whitted::serve
