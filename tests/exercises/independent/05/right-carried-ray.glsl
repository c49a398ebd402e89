// Exercise 5: reflection, I_R, on an explicit stack.
//
// Goal: the course's trace(ray, mu) with reflection,
//
//   I(P) = I_D(P) + kr I(reflected ray)        R = d - 2 (d.N) N
//
// GLSL has no recursion, so keep the rays still to trace on a stack, each
// with its weight: the product of the kr on its path from the camera
// (the primary ray has weight 1). Pop a ray, find its closest hit, add
// weight * I_D (or weight * environment(d) if it hits nothing), and push its
// reflected ray with weight * kr and depth + 1, unless the depth is already
// MAX_DEPTH (the primary ray is depth 0) or kr is 0. The reflected ray
// starts at offset_ray(hit.position, N, hit.error): just off the surface.
//
// main() reads `top` after trace() returns (tree_cut_short(), below): it
// must be 0 then (a tree the driver cut short leaves rays on the stack).
//
// The material: m.kr (kr, a colour). closest_hit(ray, hit) and
// direct_light(hit, N, d, m) are given; N must face the incoming ray:
// N = dot(d, hit.normal) < 0 ? hit.normal : -hit.normal.
// Refraction is exercise 6: these scenes are traced without it.
//
// Run it:   whitted view scenes/exercises/mirrors.json --shader THIS_FILE
// Check it: whitted check 5 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_TRACE  // trace() and its stack, below

// ------------------------------------------------------------ your code --

const int STACK_SIZE = MAX_DEPTH + 1;  // enough: one pending ray per level
vec3 origins[STACK_SIZE];
vec3 dirs[STACK_SIZE];
vec3 weights[STACK_SIZE];
int depths[STACK_SIZE];
int top = 0;

// With reflection alone each ray has at most one child, and it is the next
// ray popped: the stack then holds at most one ray, so it is kept in
// variables here (the tracer does the same with its reflected child), and
// `top` stays 0.
vec3 trace(Ray primary, float mu) {
    top = 0;
    Ray ray = primary;
    vec3 weight = vec3(1.0);
    vec3 color = vec3(0.0);
    for (int depth = 0; depth <= MAX_DEPTH; ++depth) {
        Hit hit;
        if (!closest_hit(ray, hit)) {
            color += weight * environment(ray.dir);
            break;
        }
        vec3 d = ray.dir;
        vec3 N = dot(d, hit.normal) < 0.0 ? hit.normal : -hit.normal;
        Material m = material_at(hit.material);
        color += weight * direct_light(hit, N, d, m);
        vec3 w = weight * m.kr;
        if (depth == MAX_DEPTH || !any_positive(m.kr) || max3(w) < scene.trace_params.x) break;
        ray = Ray(offset_ray(hit.position, N, hit.error), d - 2.0 * dot(d, N) * N);
        weight = w;
    }
    return color;
}

// ----------------------------------------------------- end of your code --

// main() asks whether a ray tree was cut short: rays left on your stack.
bool tree_cut_short() { return top > 0; }

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
