// What every stage sees: the scene block, the types, the ray counters, and a
// prototype of every stage function, so that a stage may call a stage that
// comes after it in whitted.frag.glsl. The host puts this file in front of
// any program that includes the tracer (app/gl/shader_source.cpp): an
// exercise's file holds its stage first and includes the tracer last, and
// its code needs Ray, Hit and scene before that (docs/extending-the-shader.md,
// "Replacing a stage"). The tracer includes it too; the guard keeps one copy.
//
// A prototype of a function that no program defines is harmless as long as
// no code calls it (Mesa refuses to link a call to an undefined function
// even where it is never reached). A stage's own helpers (the closest hit's per-sphere step, say) get
// no prototype: no other stage calls them.
// Each prototype sits under the same feature test as its definition. The
// stages a student calls (the board, the inner surface, the panorama) are
// defined in every program and answer "none" in a scene without the
// feature, so an exercise's code needs no HAS_* test of its own.
#ifndef WHITTED_PRELUDE
#define WHITTED_PRELUDE 1

#include "scene.glsl"        // the scene's uniform block, Material, Sphere, Light
#include "ray.glsl"          // Ray, Hit, offsets
#include "stats.glsl"        // ray counters (render --stats)

#ifdef WHITTED_UB_CHECKS
// The checker's, in a student's programs only: pow(x, y) is undefined in
// GLSL for x < 0, and for x = 0 with y <= 0; atan(y, x) for x = y = 0. One
// driver returns a number there, another NaN, so a file that passes here
// could break on the student's GPU. Every pow() and atan() after this point
// goes through these, which give NaN there (as some GPUs do: a result that
// never uses the value is unharmed) and note the call; main() tells the
// checker (alpha 2 + the bits, lib/main.glsl), which names it in the hint.
const int WHITTED_UNDEFINED_POW = 1;
const int WHITTED_UNDEFINED_ATAN = 2;
int whitted_undefined = 0;
float whitted_nan() { return uintBitsToFloat(0x7fc00000u); }
float whitted_pow(float x, float y) {
    if (!(x < 0.0 || (x == 0.0 && y <= 0.0))) return pow(x, y);
    whitted_undefined |= WHITTED_UNDEFINED_POW;
    return whitted_nan();
}
vec2 whitted_pow(vec2 x, vec2 y) { return vec2(whitted_pow(x.x, y.x), whitted_pow(x.y, y.y)); }
vec3 whitted_pow(vec3 x, vec3 y) { return vec3(whitted_pow(x.xy, y.xy), whitted_pow(x.z, y.z)); }
vec4 whitted_pow(vec4 x, vec4 y) { return vec4(whitted_pow(x.xy, y.xy), whitted_pow(x.zw, y.zw)); }
float whitted_atan(float y_over_x) { return atan(y_over_x); }
float whitted_atan(float y, float x) {
    if (!(x == 0.0 && y == 0.0)) return atan(y, x);
    whitted_undefined |= WHITTED_UNDEFINED_ATAN;
    return whitted_nan();
}
vec2 whitted_atan(vec2 y_over_x) { return atan(y_over_x); }
vec3 whitted_atan(vec3 y_over_x) { return atan(y_over_x); }
vec4 whitted_atan(vec4 y_over_x) { return atan(y_over_x); }
vec2 whitted_atan(vec2 y, vec2 x) { return vec2(whitted_atan(y.x, x.x), whitted_atan(y.y, x.y)); }
vec3 whitted_atan(vec3 y, vec3 x) { return vec3(whitted_atan(y.xy, x.xy), whitted_atan(y.z, x.z)); }
vec4 whitted_atan(vec4 y, vec4 x) { return vec4(whitted_atan(y.xy, x.xy), whitted_atan(y.zw, x.zw)); }
#define pow whitted_pow
#define atan whitted_atan
// An index outside an array is undefined too (llvmpipe reads 0 and drops
// the write; another GPU may not): the host makes each of the student's
// `a[i]` a[whitted_index(i, a.length())] (app/gl/undefined_checks.hpp).
const int WHITTED_UNDEFINED_INDEX = 4;
int whitted_index(int i, int n) {
    if (i >= 0 && i < n) return i;
    whitted_undefined |= WHITTED_UNDEFINED_INDEX;
    return clamp(i, 0, n - 1);
}
int whitted_index(uint i, int n) { return whitted_index(i < uint(n) ? int(i) : n, n); }
// And `%` with a negative operand (Mesa floors it, other GPUs truncate): the
// host makes each of the student's `a % b` whitted_mod(a, b), which gives
// what a truncating GPU gives (-3 % 2 = -1) and notes it.
const int WHITTED_UNDEFINED_MOD = 8;
int whitted_mod(int a, int b) {
    if (a >= 0 && b >= 0) return a % b;
    whitted_undefined |= WHITTED_UNDEFINED_MOD;
    int r = abs(a) % abs(b);
    return a < 0 ? -r : r;
}
uint whitted_mod(uint a, uint b) { return a % b; }
ivec2 whitted_mod(ivec2 a, ivec2 b) { return ivec2(whitted_mod(a.x, b.x), whitted_mod(a.y, b.y)); }
ivec3 whitted_mod(ivec3 a, ivec3 b) { return ivec3(whitted_mod(a.xy, b.xy), whitted_mod(a.z, b.z)); }
ivec4 whitted_mod(ivec4 a, ivec4 b) { return ivec4(whitted_mod(a.xy, b.xy), whitted_mod(a.zw, b.zw)); }
ivec2 whitted_mod(ivec2 a, int b) { return whitted_mod(a, ivec2(b)); }
ivec3 whitted_mod(ivec3 a, int b) { return whitted_mod(a, ivec3(b)); }
ivec4 whitted_mod(ivec4 a, int b) { return whitted_mod(a, ivec4(b)); }
ivec2 whitted_mod(int a, ivec2 b) { return whitted_mod(ivec2(a), b); }
ivec3 whitted_mod(int a, ivec3 b) { return whitted_mod(ivec3(a), b); }
ivec4 whitted_mod(int a, ivec4 b) { return whitted_mod(ivec4(a), b); }
uvec2 whitted_mod(uvec2 a, uvec2 b) { return a % b; }
uvec3 whitted_mod(uvec3 a, uvec3 b) { return a % b; }
uvec4 whitted_mod(uvec4 a, uvec4 b) { return a % b; }
uvec2 whitted_mod(uvec2 a, uint b) { return a % b; }
uvec3 whitted_mod(uvec3 a, uint b) { return a % b; }
uvec4 whitted_mod(uvec4 a, uint b) { return a % b; }
#endif

// lib/sphere.glsl (exercise 1)
bool sphere_roots(Ray ray, vec3 center, float radius,
                  out float t_near, out float t_far, out vec3 l, out float sqrt_disc, out float t_err);
bool sphere_surface_root(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 rel);
void sphere_surface_hit(Ray ray, vec3 center, float radius, float t, vec3 rel, out vec3 p, out vec3 n,
                        out float error);
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error);
int sphere_crossings(Ray ray, vec3 center, float radius, float t_max);

// lib/checker.glsl (exercise 4)
int checker_material(vec3 p);
bool hit_checker(Ray ray, float t_max, out float t, out vec3 p);

// lib/shell.glsl (exercise 7)
bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit);
int inner_crossings(Ray ray, Sphere s, float dist);

// lib/bvh.glsl
#if USE_BVH
Sphere bvh_sphere(int i);
vec3 bvh_inverse_dir(vec3 d);
bool hit_box(vec3 origin, vec3 inv_dir, vec3 lo, vec3 hi, float t_max);
void bvh_begin();
bool bvh_next_leaf(Ray ray, vec3 inv_dir, float t_max, out int first, out int count);
#endif

// lib/closest_hit.glsl (exercise 1)
bool closest_hit(Ray ray, out Hit hit);

// lib/shadow.glsl (exercise 3)
bool shadow_through(Ray ray, Sphere sp, float dist, inout vec3 s);
vec3 shadow_factor(Ray ray, float dist);

// lib/panorama.glsl
vec3 panorama_texels(vec2 uv);

// lib/environment.glsl (exercise 4)
vec3 environment(vec3 d);

// lib/shade.glsl (exercise 2)
float phong_specular(float r_dot_v, float shininess);
vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m);

// lib/refraction.glsl (exercise 6)
void refraction_indices(Hit hit, bool entering, float mu, out float eta_i, out float eta_t, out vec3 Nt);
bool refract_dir(vec3 d, vec3 N, float eta_i, float eta_t, out vec3 T);

// lib/trace.glsl (exercises 5, 6)
bool tree_cut_short();
vec3 trace(Ray primary, float mu);

// lib/camera.glsl (exercise 1)
Ray primary_ray(vec2 pixel);

// lib/main.glsl (exercise 8)
vec2 sample_position(ivec2 pixel, int a, int b, int aa, vec2 offset);
#endif
