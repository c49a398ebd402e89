// What a program is compiled for: the scene's counts and the features it
// uses. The defines it produces are the only per-scene shader text, and they
// are generated, never written by hand. Equal features give the same program.
#pragma once

#include <string>

#include "core/scene.hpp"

namespace whitted::gl {

// What the viewer's switches leave on (everything, for headless frames).
struct Toggles {
    bool shadows = true, reflection = true, refraction = true, panorama = true;
    bool operator==(const Toggles&) const = default;
};

// Whether the spheres are searched through a hierarchy (sphere_bvh.hpp):
// Auto from kBvhMinSpheres spheres on, or always, or never.
enum class BvhMode { Auto, On, Off };

struct ProgramFeatures {
    int max_depth = 0;
    bool specialized = true;  // counts as constants; code for absent features removed
    int num_spheres = 0, num_lights = 0;
    int sphere_capacity = 1, light_capacity = 1, material_capacity = 1;
    bool checker = false, panorama = false, reflection = false, transmission = false, shells = false;
    bool shadows = true;
    bool course_shadow = false, course_index = false, course_tir = false;  // the course model's simplifications
    bool naive = false;  // textbook numerics, the stress suite's negative control
    bool count_rays = false;  // ray statistics: GLSL 4.30 storage-buffer atomics
    bool bvh = false;  // spheres in buffer textures under a hierarchy, not in the block
    bool single_sample = false;  // specialised for one sample a pixel: main() has no aa loops
    bool copy_scene = false;     // the shader reads a per-pixel copy of the block (lib/scene.glsl)
    // With the copy: the materials, light colours, background and the board's
    // cell materials as a GLSL Scene constant, compiled in (lib/scene.glsl
    // says what still comes from the block). Empty: everything from the
    // block. Headless frames bake; the viewer, whose sliders edit materials
    // and lights, does not.
    std::string scene_constants{};
    // With the constants: only the scene's structure is compiled in (each
    // sphere's material and hollowness, the board's cell materials); the
    // materials, the lights' colours, the background and the ambient light
    // stay in the block, so the viewer's sliders edit them without a new
    // program (lib/scene.glsl).
    bool live_materials = false;
    // Baked too: every material's kr and kt is grey, so every ray's weight
    // (a product of them) is, and the stack keeps one float of it.
    bool grey_weights = false;

    std::string defines() const;
    bool operator==(const ProgramFeatures&) const = default;
};

// How a program is made beyond what the scene says, each choice named:
// features_for(scene, {.specialize = false, .bvh = BvhMode::Off}).
struct ProgramOptions {
    // false: the generic program: every feature compiled in, counts read
    // from the uniform block, arrays of a fixed capacity.
    bool specialize = true;
    bool naive = false;           // textbook numerics (ProgramFeatures::naive)
    Toggles toggles{};            // the viewer's switches
    bool count_rays = false;      // ray statistics (needs OpenGL 4.3)
    BvhMode bvh = BvhMode::Auto;  // the sphere hierarchy (sphere_bvh.hpp)
    bool bake_scene = true;       // what does not move with the camera compiled in (ProgramFeatures::scene_constants)
    bool live_materials = false;  // of that, only the structure: the materials stay editable (ProgramFeatures::live_materials)
};

// The program is made for the scene's aa; with_samples() gives the one for another.
ProgramFeatures features_for(const Scene& scene, const ProgramOptions& options = {});

// The same program for aa x aa samples a pixel (the viewer draws one jittered sample at a time).
ProgramFeatures with_samples(ProgramFeatures features, int aa);

}  // namespace whitted::gl
