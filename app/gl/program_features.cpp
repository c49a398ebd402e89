#include "program_features.hpp"

#include <algorithm>

#include "scene_upload.hpp"
#include "sphere_bvh.hpp"

namespace whitted::gl {

namespace {

// Array sizes of the generic program (and the floor of the specialised ones).
constexpr int kGenericSpheres = 64, kGenericLights = 8, kGenericMaterials = 32;
// Up to these sizes a per-pixel copy of the block pays for itself on llvmpipe
// (lib/scene.glsl): the seed scene reads about 120 floats of it.
constexpr int kCopyMaxSpheres = 16, kCopyMaxLights = 16, kCopyMaxMaterials = 16;

// Everything the scene could use, before the viewer's switches.
ProgramFeatures all_features_for(const Scene& scene, bool specialize, bool naive) {
    ProgramFeatures f{.max_depth = scene.trace.max_depth, .specialized = specialize, .num_spheres = static_cast<int>(scene.spheres.size()),
                      .num_lights = static_cast<int>(scene.lights.size()), .course_shadow = scene.trace.course_shadow(),
                      .course_index = scene.trace.course_index(), .course_tir = scene.trace.course_drops_tir(), .naive = naive};
    const int nm = static_cast<int>(scene.materials.size());
    if (!specialize) {
        f.sphere_capacity = std::max(kGenericSpheres, f.num_spheres);
        f.light_capacity = std::max(kGenericLights, f.num_lights);
        f.material_capacity = std::max(kGenericMaterials, nm);
        f.checker = f.panorama = f.reflection = f.transmission = f.shells = true;
        return f;
    }
    // GLSL has no zero-length arrays.
    f.sphere_capacity = std::max(1, f.num_spheres);
    f.light_capacity = std::max(1, f.num_lights);
    f.material_capacity = std::max(1, nm);
    f.checker = scene.checkerboard.has_value();
    f.panorama = scene.panorama.has_value();
    auto uses = [&](auto pred) {
        for (const auto& s : scene.spheres)
            if (pred(scene.materials[static_cast<std::size_t>(s.material)])) return true;
        if (scene.checkerboard)
            for (int m : scene.checkerboard->materials)
                if (pred(scene.materials[static_cast<std::size_t>(m)])) return true;
        return false;
    };
    // Secondary rays exist only below max_depth.
    f.reflection = f.max_depth > 0 && uses([](const Material& m) { return m.reflective(); });
    f.transmission = f.max_depth > 0 && uses([](const Material& m) { return m.transparent(); });
    f.shells = std::any_of(scene.spheres.begin(), scene.spheres.end(), [](const Sphere& s) { return s.hollow(); });
    return f;
}

}  // namespace

ProgramFeatures features_for(const Scene& scene, const ProgramOptions& options) {
    ProgramFeatures f = all_features_for(scene, options.specialize, options.naive);
    f.count_rays = options.count_rays;
    const int n = f.num_spheres;
    f.bvh = n > 0 && (options.bvh == BvhMode::On || (options.bvh == BvhMode::Auto && n >= kBvhMinSpheres));
    if (f.bvh) f.sphere_capacity = 1;  // the block keeps one unused entry: GLSL has no empty arrays
    f.copy_scene = f.specialized && f.sphere_capacity <= kCopyMaxSpheres && f.light_capacity <= kCopyMaxLights &&
                   f.material_capacity <= kCopyMaxMaterials;
    if (f.copy_scene && options.bake_scene) {
        f.live_materials = options.live_materials;
        f.scene_constants = scene_constants_glsl(scene, f);
        auto grey = [](const Color& c) { return c.x == c.y && c.y == c.z; };
        f.grey_weights = std::all_of(scene.materials.begin(), scene.materials.end(),
                                     [&](const Material& m) { return grey(m.kr) && grey(m.kt); });
    }
    f = with_samples(f, scene.trace.aa);
    const Toggles& toggles = options.toggles;
    f.shadows = toggles.shadows;
    f.reflection = f.reflection && toggles.reflection;
    f.transmission = f.transmission && toggles.refraction;
    f.panorama = f.panorama && toggles.panorama;
    return f;
}

ProgramFeatures with_samples(ProgramFeatures features, int aa) {
    features.single_sample = features.specialized && aa == 1;
    return features;
}

std::string ProgramFeatures::defines() const {
    auto def = [](const char* name, auto value) { return "#define " + std::string(name) + " " + std::to_string(value) + "\n"; };
    std::string s;
    s += def("MAX_DEPTH", max_depth);
    s += def("SPHERE_CAPACITY", sphere_capacity);
    s += def("LIGHT_CAPACITY", light_capacity);
    s += def("MATERIAL_CAPACITY", material_capacity);
    if (specialized) {
        s += def("NUM_SPHERES", num_spheres);
        s += def("NUM_LIGHTS", num_lights);
    } else {
        s += "#define NUM_SPHERES (scene.counts.x)\n#define NUM_LIGHTS (scene.counts.y)\n";
    }
    s += def("SPECIALIZED", int(specialized));
    s += def("COPY_SCENE", int(copy_scene));
    if (!scene_constants.empty()) s += "#define SCENE_CONSTANTS " + scene_constants + "\n";
    for (const auto& [name, on] :
         {std::pair{"SINGLE_SAMPLE", single_sample}, {"LIVE_MATERIALS", live_materials}, {"GREY_WEIGHTS", grey_weights},
          {"HAS_CHECKER", checker}, {"HAS_PANORAMA", panorama}, {"HAS_REFLECTION", reflection}, {"HAS_TRANSMISSION", transmission},
          {"HAS_SHELLS", shells}, {"HAS_SHADOWS", shadows}, {"MODEL_COURSE_SHADOW", course_shadow}, {"MODEL_COURSE_INDEX", course_index},
          {"MODEL_COURSE_TIR", course_tir}, {"NAIVE_NUMERICS", naive}, {"COUNT_RAYS", count_rays}, {"USE_BVH", bvh}})
        s += def(name, int(on));
    return s;
}

}  // namespace whitted::gl
