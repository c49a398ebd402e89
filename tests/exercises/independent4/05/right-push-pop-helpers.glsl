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
// MAX_DEPTH (the primary ray is depth 0), or kr is 0, or weight * kr is
// below min_weight() in every channel (the scene's min_weight: a ray that
// weighs less is not worth tracing; 0, the default, traces every ray). The
// reflected ray starts at offset_ray(hit.position, N, hit.error): just off
// the surface.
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

void push_ray(vec3 o, vec3 d, vec3 w, int depth) {
    if (top >= STACK_SIZE) return;   // cannot happen: one pending ray per level
    origins[top] = o;
    dirs[top] = d;
    weights[top] = w;
    depths[top] = depth;
    ++top;
}

// A child with coefficient k and weight w is traced unless k is 0, or w is
// below min_weight in every channel.
bool worth_it(vec3 k, vec3 w) {
    if (all(equal(k, vec3(0.0)))) return false;
    return any(greaterThanEqual(w, vec3(min_weight())));
}

// The colour seen along the primary ray, travelling in a medium of index mu.
vec3 trace(Ray primary, float mu) {
    top = 0;
    vec3 color = vec3(0.0);
    push_ray(primary.origin, primary.dir, vec3(1.0), 0);
    while (top > 0) {
        --top;
        Ray ray = Ray(origins[top], dirs[top]);
        vec3 w = weights[top];
        int depth = depths[top];

        Hit hit;
        if (!closest_hit(ray, hit)) {
            color += w * environment(ray.dir);
            continue;
        }
        vec3 d = ray.dir;
        vec3 N = dot(d, hit.normal) < 0.0 ? hit.normal : -hit.normal;
        Material m = scene.materials[hit.material];
        color += w * direct_light(hit, N, d, m);

        vec3 child_w = w * m.kr;
        if (depth < MAX_DEPTH && worth_it(m.kr, child_w))
            push_ray(offset_ray(hit.position, N, hit.error), normalize(reflect(d, N)), child_w, depth + 1);
    }
    return color;
}

// ----------------------------------------------------- end of your code --

// main() asks whether a ray tree was cut short: rays left on your stack.
bool tree_cut_short() { return top > 0; }

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
