// The scene on the GPU: a std140 uniform block (mirroring
// shaders/lib/scene.glsl), the panorama texture and, for many spheres, the
// sphere hierarchy in two buffer textures (sphere_bvh.hpp). Positions are made
// camera-relative in double precision before the conversion to float.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "gl.hpp"
#include "program_features.hpp"

namespace whitted::gl {

// The bytes of the SceneBlock uniform block for `scene` laid out for `features`.
std::vector<std::byte> scene_block_bytes(const Scene& scene, const ProgramFeatures& features);

// The same block as a GLSL `Scene(...)` constant (ProgramFeatures::scene_constants),
// every float printed so that it reads back to the same bits. The members the
// shader's copy takes from the block (camera, light positions, spheres, the
// board's plane, bounds and phase, min_weight) are 0 here, so the text does
// not change with the camera; with features.live_materials, neither are the
// materials, the lights' colours, the background and the ambient light, so
// it does not change with the viewer's sliders either.
std::string scene_constants_glsl(const Scene& scene, const ProgramFeatures& features);

class SceneResources {
public:
    // Uploads the block and the panorama; throws InputError when the scene
    // exceeds this GL's limits (naming the limit).
    SceneResources(const Scene& scene, const ProgramFeatures& features);
    ~SceneResources();
    SceneResources(const SceneResources&) = delete;
    SceneResources& operator=(const SceneResources&) = delete;

    // Rewrites the uniform block (e.g. after the viewer moved a light).
    void update(const Scene& scene, const ProgramFeatures& features);
    // Binds the block to binding point 0 and the panorama to texture unit 0.
    void bind(GLuint program) const;

private:
    void upload_bvh(const Scene& scene, const ProgramFeatures& features);

    GLuint ubo_ = 0, panorama_ = 0;
    GLuint bvh_buffers_[2] = {0, 0}, bvh_textures_[2] = {0, 0};  // nodes, spheres
    std::size_t size_ = 0;
};

}  // namespace whitted::gl
