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

void push_ray(vec3 origin, vec3 dir, vec3 weight, int depth) {
    origins[top] = origin;
    dirs[top] = dir;
    weights[top] = weight;
    depths[top] = depth;
    top++;
}

void pop_ray(out Ray ray, out vec3 weight, out int depth) {
    top--;
    ray = Ray(origins[top], dirs[top]);
    weight = weights[top];
    depth = depths[top];
}

// Whether the reflected ray is worth tracing: kr is not 0, and its weight
// reaches min_weight (scene.trace_params.x) in some channel.
bool worth_it(vec3 kr, vec3 w) {
    return (kr.r > 0.0 || kr.g > 0.0 || kr.b > 0.0) && max(w.r, max(w.g, w.b)) >= scene.trace_params.x;
}

// trace() with push/pop helpers and the built-in reflect() (d - 2 (N.d) N).
vec3 trace(Ray primary, float mu) {
    top = 0;
    vec3 color = vec3(0.0);
    push_ray(primary.origin, primary.dir, vec3(1.0), 0);
    // Each ray pushes at most one: at most MAX_DEPTH + 1 rays in all.
    for (int visit = 0; visit <= MAX_DEPTH && top > 0; ++visit) {
        Ray ray;
        vec3 weight;
        int depth;
        pop_ray(ray, weight, depth);
        Hit hit;
        bool found = closest_hit(ray, hit);
        if (found) {
            vec3 N = dot(ray.dir, hit.normal) < 0.0 ? hit.normal : -hit.normal;
            Material m = material_at(hit.material);
            color += weight * direct_light(hit, N, ray.dir, m);
            if (depth != MAX_DEPTH && worth_it(m.kr, weight * m.kr))
                push_ray(offset_ray(hit.position, N, hit.error), normalize(reflect(ray.dir, N)), weight * m.kr,
                         depth + 1);
        } else {
            color += weight * environment(ray.dir);
        }
    }
    return color;
}

// ----------------------------------------------------- end of your code --

// main() asks whether a ray tree was cut short: rays left on your stack.
bool tree_cut_short() { return top > 0; }

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
