// The scene as the host uploads it (app/gl/scene_upload.cpp mirrors this
// layout byte for byte). All positions are relative to the camera: the host
// subtracts the camera position in double precision before converting to
// float, so the camera sits at the origin and float error stays small.
//
// The host defines, before this file:
//   MAX_DEPTH                    deepest ray level (primary = 0)
//   SPHERE_CAPACITY, LIGHT_CAPACITY, MATERIAL_CAPACITY   array sizes
//   NUM_SPHERES, NUM_LIGHTS      constants, or uniform reads when generic
//   SPECIALIZED                  1 when features absent from the scene are compiled out
//   COUNT_RAYS                   1 for ray statistics (lib/stats.glsl; needs GLSL 4.30)
//   HAS_CHECKER, HAS_PANORAMA, HAS_REFLECTION, HAS_TRANSMISSION, HAS_SHELLS, HAS_SHADOWS
//   MODEL_COURSE_SHADOW, MODEL_COURSE_INDEX, MODEL_COURSE_TIR
//                                the slides' simplifications (docs/course-mode.md)
//   USE_BVH                      1: the spheres are in u_bvh_spheres under a hierarchy
//                                (u_bvh_nodes, app/gl/sphere_bvh.hpp), not in the block
//   NAIVE_NUMERICS               the textbook numerics (naive quadratic, fixed
//                                epsilon, world coordinates): a negative control

struct Material {
    vec4 ka_shininess;  // rgb: ka (ambient),  a: Phong exponent
    vec4 kd_ior;        // rgb: kd (diffuse),  a: index of refraction
    vec4 ks;            // rgb: ks (specular)
    vec4 kr;            // rgb: kr (reflection weight)
    vec4 kt;            // rgb: kt (transmission weight)
};

struct Sphere {
    vec4 center_radius;   // xyz: centre, w: outer radius
    vec4 inner_material;  // x: inner radius (0 for a solid sphere), y: material index
};

struct Light {
    vec4 position;  // xyz
    vec4 color;     // rgb: I_l
};

layout(std140) uniform SceneBlock {
    vec4 cam_origin;        // xyz: the camera position: 0, except in the textbook (NAIVE_NUMERICS) variant
    vec4 cam_forward;       // f
    vec4 cam_right;         // r * tan(vfov/2) * W/H
    vec4 cam_up;            // u * tan(vfov/2)
    vec4 background;        // rgb; w: 1 when a panorama replaces it
    vec4 ambient;           // rgb: Ia
    vec4 checker;           // x: height, y: cell size, z: 1 if the board has an extent, w: 1 if there is a board
    vec4 checker_bounds;    // x..y: x range, z..w: z range (with an extent)
    vec4 checker_phase;     // xz: camera position mod 2*size (keeps the cells' parity)
    ivec4 checker_materials;// x: even cells, y: odd cells
    ivec4 counts;           // x: spheres, y: lights (read by the generic program)
    vec4 trace_params;      // x: min_weight
    Light lights[LIGHT_CAPACITY];
    Material materials[MATERIAL_CAPACITY];
    Sphere spheres[SPHERE_CAPACITY];
} scene;

uniform ivec2 u_image_size;  // W, H of the whole image (the tile's pixels are a part of it)
#if USE_BVH
uniform samplerBuffer u_bvh_nodes;    // 2 texels a node: (min.xyz, first), (max.xyz, count)
uniform samplerBuffer u_bvh_spheres;  // 2 texels a sphere, leaf order: Sphere's two vec4s
#endif

uniform sampler2D u_panorama;  // equirectangular, RGB32F, row 0 = top (v = 0)
