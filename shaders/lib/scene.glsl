// The scene as the host uploads it (app/gl/scene_layout.hpp describes this
// layout byte for byte). All positions are relative to the camera: the host
// subtracts the camera position in double precision before converting to
// float, so the camera sits at the origin and float error stays small.
//
// The host defines, before this file:
//   MAX_DEPTH                    deepest ray level (primary = 0)
//   SPHERE_CAPACITY, LIGHT_CAPACITY, MATERIAL_CAPACITY   array sizes
//   NUM_SPHERES, NUM_LIGHTS      constants, or uniform reads when generic
//   SPECIALIZED                  1 when features absent from the scene are compiled out
//   COPY_SCENE                   1: the stages read a per-pixel copy of the block (below)
//   SCENE_CONSTANTS              (with the copy, headless) the block as a Scene constant, but for the
//                                members that move with the camera (app/gl/scene_upload.cpp)
//   LIVE_MATERIALS               1 (with the constants, the viewer): the materials, light colours,
//                                background and ambient from the block; only the structure compiled in
//                                (and which kr and kt are zero)
//   SINGLE_SAMPLE                1: a program for one sample a pixel, without the aa loops (lib/main.glsl)
//   GREY_WEIGHTS                 1: every kr and kt is grey, and so is every weight (lib/trace.glsl)
//   COUNT_RAYS                   1 for ray statistics (lib/stats.glsl; needs GLSL 4.30)
//   HAS_CHECKER, HAS_PANORAMA, HAS_REFLECTION, HAS_TRANSMISSION, HAS_SHELLS, HAS_SHADOWS
//   MODEL_COURSE_SHADOW, MODEL_COURSE_INDEX, MODEL_COURSE_TIR
//                                the slides' simplifications (docs/course-mode.md)
//   USE_BVH                      1: the spheres are in u_bvh_spheres under a hierarchy
//                                (u_bvh_nodes, app/gl/sphere_bvh.hpp), not in the block
//   NAIVE_NUMERICS               the textbook numerics (naive quadratic, fixed
//                                epsilon, world coordinates): a negative control

// In std140 a vec3 takes 16 bytes unless a float follows it, which then
// fills the fourth: these structs are the host's bytes as they are
// (app/gl/scene_layout.hpp describes them once; a test checks every offset).
struct Material {
    vec3 ka;          // ambient
    float shininess;  // Phong exponent
    vec3 kd;          // diffuse
    float ior;        // index of refraction
    vec3 ks;          // specular
    vec3 kr;          // reflection weight
    vec3 kt;          // transmission weight
};

struct Sphere {
    vec3 center;
    float radius;        // outer radius
    float inner_radius;  // 0 for a solid sphere
    int material;        // index into scene.materials
};

struct Light {
    vec3 position;
    vec3 color;  // I_l
};

// Everything the shader knows about the scene. The host uploads it as the
// uniform block SceneBlock; the stages read it as `scene`.
struct Scene {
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
};

layout(std140) uniform SceneBlock {
    Scene scene_block;  // std140 lays a struct out as it would its members: the host's bytes are the same
};

#if COPY_SCENE
// One copy per pixel, made before main() runs. Mesa's llvmpipe reads a
// uniform lane by lane (a gather of 8 loads per float) at every use, and a
// ray tree uses the spheres, lights and materials again and again; reading
// them once is faster (docs/benchmark.md, "What the shaders' fast paths
// cost"). The host
// sets COPY_SCENE in specialised programs with small arrays only: copying
// the generic program's 64 spheres per pixel would cost more than it saves.
Scene copy_scene() {
#ifdef SCENE_CONSTANTS
    // The host compiled in the materials, the lights' colours, the background
    // and the board's cell materials, which the compiler then folds. The camera, the positions and min_weight come from the block, and
    // so do the spheres and the board's plane: folded into the careful
    // arithmetic of lib/sphere.glsl, constant radii broke the thin-shell and
    // TIR cases of the stress suite.
    const Scene baked = SCENE_CONSTANTS;
    Scene s = baked;
    s.cam_origin = scene_block.cam_origin;
    s.cam_forward = scene_block.cam_forward;
    s.cam_right = scene_block.cam_right;
    s.cam_up = scene_block.cam_up;
    s.checker = scene_block.checker;
    s.checker_bounds = scene_block.checker_bounds;
    s.checker_phase = scene_block.checker_phase;
    s.trace_params = scene_block.trace_params;
    for (int i = 0; i < LIGHT_CAPACITY; ++i) s.lights[i].position = scene_block.lights[i].position;
    for (int i = 0; i < SPHERE_CAPACITY; ++i) {
        s.spheres[i] = scene_block.spheres[i];
        // A sphere's material and whether it is hollow are compiled in too:
        // the material's constants then fold into the shadow and shading
        // code, and a solid sphere's inner surface is no code at all.
        s.spheres[i].material = baked.spheres[i].material;
        if (baked.spheres[i].inner_radius == 0.0) s.spheres[i].inner_radius = 0.0;
    }
#if LIVE_MATERIALS
    // The viewer's program: only the structure above is compiled in; what
    // its sliders edit comes from the block, so an edit needs no new program.
    s.background = scene_block.background;
    s.ambient = scene_block.ambient;
    for (int i = 0; i < LIGHT_CAPACITY; ++i) s.lights[i].color = scene_block.lights[i].color;
    // A kr or kt the constant has as zero stays the constant zero (the host
    // marks the others with 1): the rays it would spawn fold away.
    for (int i = 0; i < MATERIAL_CAPACITY; ++i) {
        s.materials[i] = scene_block.materials[i];
        if (baked.materials[i].kr.x == 0.0) s.materials[i].kr = vec3(0.0);
        if (baked.materials[i].kt.x == 0.0) s.materials[i].kt = vec3(0.0);
    }
#endif
#else
    // Member by member: a copy of the whole struct at once leaves it in
    // memory, where every read is slow.
    Scene s;
    s.cam_origin = scene_block.cam_origin;
    s.cam_forward = scene_block.cam_forward;
    s.cam_right = scene_block.cam_right;
    s.cam_up = scene_block.cam_up;
    s.background = scene_block.background;
    s.ambient = scene_block.ambient;
    s.checker = scene_block.checker;
    s.checker_bounds = scene_block.checker_bounds;
    s.checker_phase = scene_block.checker_phase;
    s.checker_materials = scene_block.checker_materials;
    s.counts = scene_block.counts;
    s.trace_params = scene_block.trace_params;
    for (int i = 0; i < LIGHT_CAPACITY; ++i) s.lights[i] = scene_block.lights[i];
    for (int i = 0; i < MATERIAL_CAPACITY; ++i) s.materials[i] = scene_block.materials[i];
    for (int i = 0; i < SPHERE_CAPACITY; ++i) s.spheres[i] = scene_block.spheres[i];
#endif
    return s;
}
Scene scene = copy_scene();
#else
#define scene scene_block
#endif

// The scene's min_weight: a child ray whose weight is below it in every
// channel is not traced (docs/model.md, "Weights and min_weight").
float min_weight() { return scene.trace_params.x; }

// Whether the scene has a panorama (else a ray that hits nothing sees
// scene.background.rgb). A constant in a specialised program.
bool has_panorama() {
#if !HAS_PANORAMA
    return false;
#elif SPECIALIZED
    return true;
#else
    return scene.background.w > 0.5;
#endif
}

// The checkerboard floor by name: the block packs it into scene.checker,
// checker_bounds, checker_phase and checker_materials (exercise 4 reads it
// here; the tracer's own code reads the packed fields).
struct Board {
    float height;         // the plane y = height
    float cell_size;      // the side of a square cell
    bool has_extent;      // false: the plane goes on for ever
    vec2 x_range;         // with an extent: x_range.x <= x <= x_range.y,
    vec2 z_range;         //   and the same for z
    vec2 phase;           // add to p.xz before taking the cells
    int first_material;   // the even cells' material index
    int second_material;  // the odd cells'
};

Board board() {
    return Board(scene.checker.x, scene.checker.y, scene.checker.z > 0.5, scene.checker_bounds.xy,
                 scene.checker_bounds.zw, scene.checker_phase.xz, scene.checker_materials.x,
                 scene.checker_materials.y);
}

// Material i. With the copy, an index that differs from pixel to pixel
// would make the driver gather the copy from memory as slowly as the block;
// picking among the few materials with constant indices keeps them in
// registers.
Material material_at(int i) {
#if COPY_SCENE && LIVE_MATERIALS && MAX_DEPTH == 0
    // The viewer's depth-0 program meets one material a pixel: gathering it
    // from the block costs less than copying them all (the copy is then unused).
    return scene_block.materials[i];
#elif COPY_SCENE
    Material m = scene.materials[0];
    for (int k = 1; k < MATERIAL_CAPACITY; ++k)
        if (i == k) m = scene.materials[k];
    return m;
#else
    return scene.materials[i];
#endif
}

uniform ivec2 u_image_size;  // W, H of the whole image (the tile's pixels are a part of it)
#if USE_BVH
uniform samplerBuffer u_bvh_nodes;    // 2 texels a node: (min.xyz, first), (max.xyz, count)
uniform samplerBuffer u_bvh_spheres;  // 2 texels a sphere, leaf order: Sphere's two vec4s
#endif

uniform sampler2D u_panorama;  // equirectangular, RGB32F, row 0 = top (v = 0)
