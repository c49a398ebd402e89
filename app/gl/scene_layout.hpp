// The scene's uniform block, byte by byte: the one description on the host
// of the structs lib/scene.glsl declares (Scene, Light, Material, Sphere) in
// std140. The upload writes these structs; the baked constants
// (scene_constants_glsl) are written member by member from the tables; a
// GL test compares every member's offset with what the linker reports.
#pragma once

#include <cstddef>
#include <cstdint>

namespace whitted::gl {

struct Vec4 {
    float x = 0, y = 0, z = 0, w = 0;
};
struct IVec4 {
    std::int32_t x = 0, y = 0, z = 0, w = 0;
};
// std140: a vec3 is aligned to 16 bytes and a float after it takes its
// fourth component; a lone vec3 still occupies 16.
struct GpuHeader {
    Vec4 cam_origin, cam_forward, cam_right, cam_up, background, ambient, checker, checker_bounds, checker_phase;
    IVec4 checker_materials, counts;
    Vec4 trace_params;
};
struct GpuLight {
    Vec4 position;  // xyz (w unused)
    Vec4 color;     // rgb
};
struct GpuMaterial {
    float ka[3], shininess;
    float kd[3], ior;
    float ks[3], pad0;
    float kr[3], pad1;
    float kt[3], pad2;
};
struct GpuSphere {
    float center[3], radius;
    float inner_radius;
    std::int32_t material;
    float pad[2];
};

enum class GlslType { Float, Int, Vec3, Vec4, IVec4 };

struct BlockMember {
    const char* name;  // as in lib/scene.glsl
    GlslType type;
    std::size_t offset;  // from the start of its struct
};

inline constexpr BlockMember kHeaderMembers[] = {
    {"cam_origin", GlslType::Vec4, offsetof(GpuHeader, cam_origin)},
    {"cam_forward", GlslType::Vec4, offsetof(GpuHeader, cam_forward)},
    {"cam_right", GlslType::Vec4, offsetof(GpuHeader, cam_right)},
    {"cam_up", GlslType::Vec4, offsetof(GpuHeader, cam_up)},
    {"background", GlslType::Vec4, offsetof(GpuHeader, background)},
    {"ambient", GlslType::Vec4, offsetof(GpuHeader, ambient)},
    {"checker", GlslType::Vec4, offsetof(GpuHeader, checker)},
    {"checker_bounds", GlslType::Vec4, offsetof(GpuHeader, checker_bounds)},
    {"checker_phase", GlslType::Vec4, offsetof(GpuHeader, checker_phase)},
    {"checker_materials", GlslType::IVec4, offsetof(GpuHeader, checker_materials)},
    {"counts", GlslType::IVec4, offsetof(GpuHeader, counts)},
    {"trace_params", GlslType::Vec4, offsetof(GpuHeader, trace_params)},
};
inline constexpr BlockMember kLightMembers[] = {
    {"position", GlslType::Vec3, offsetof(GpuLight, position)},
    {"color", GlslType::Vec3, offsetof(GpuLight, color)},
};
inline constexpr BlockMember kMaterialMembers[] = {
    {"ka", GlslType::Vec3, offsetof(GpuMaterial, ka)},   {"shininess", GlslType::Float, offsetof(GpuMaterial, shininess)},
    {"kd", GlslType::Vec3, offsetof(GpuMaterial, kd)},   {"ior", GlslType::Float, offsetof(GpuMaterial, ior)},
    {"ks", GlslType::Vec3, offsetof(GpuMaterial, ks)},   {"kr", GlslType::Vec3, offsetof(GpuMaterial, kr)},
    {"kt", GlslType::Vec3, offsetof(GpuMaterial, kt)},
};
inline constexpr BlockMember kSphereMembers[] = {
    {"center", GlslType::Vec3, offsetof(GpuSphere, center)},
    {"radius", GlslType::Float, offsetof(GpuSphere, radius)},
    {"inner_radius", GlslType::Float, offsetof(GpuSphere, inner_radius)},
    {"material", GlslType::Int, offsetof(GpuSphere, material)},
};

// The std140 rules the tables rely on, checked where they are written.
static_assert(sizeof(GpuHeader) == 12 * 16 && sizeof(GpuLight) == 32 && sizeof(GpuMaterial) == 80 && sizeof(GpuSphere) == 32);
static_assert(offsetof(GpuMaterial, shininess) == 12 && offsetof(GpuMaterial, ior) == 28 && offsetof(GpuMaterial, kr) == 48);
static_assert(offsetof(GpuSphere, radius) == 12 && offsetof(GpuSphere, inner_radius) == 16 && offsetof(GpuSphere, material) == 20);

// Where each array starts in the block, for capacities (lights, materials, spheres).
struct BlockArrays {
    std::size_t lights, materials, spheres, end;
};
inline BlockArrays block_arrays(int light_capacity, int material_capacity, int sphere_capacity) {
    BlockArrays a;
    a.lights = sizeof(GpuHeader);
    a.materials = a.lights + static_cast<std::size_t>(light_capacity) * sizeof(GpuLight);
    a.spheres = a.materials + static_cast<std::size_t>(material_capacity) * sizeof(GpuMaterial);
    a.end = a.spheres + static_cast<std::size_t>(sphere_capacity) * sizeof(GpuSphere);
    return a;
}

}  // namespace whitted::gl
