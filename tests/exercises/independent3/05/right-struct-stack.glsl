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

// The pending rays as one array of structs instead of one array per field.
const int STACK_SIZE = MAX_DEPTH + 1;  // enough: one pending ray per level
struct Pending {
    vec3 origin;
    vec3 dir;
    vec3 weight;  // the product of kr on the path from the camera
    int depth;    // 0 for the primary ray
};
Pending pending[STACK_SIZE];
int top = 0;

// Whether a reflected ray of weight w (through a surface of reflectance kr)
// is traced: kr not 0, and w at least min_weight() in some channel.
bool worth_it(vec3 kr, vec3 w) {
    return any(greaterThan(kr, vec3(0.0))) && any(greaterThanEqual(w, vec3(min_weight())));
}

// The colour seen along the primary ray, travelling in a medium of index mu.
vec3 trace(Ray primary, float mu) {
    top = 0;
    vec3 color = vec3(0.0);
    pending[top++] = Pending(primary.origin, primary.dir, vec3(1.0), 0);
    while (top > 0) {
        Pending e = pending[--top];
        Ray ray = Ray(e.origin, e.dir);
        Hit hit;
        if (!closest_hit(ray, hit)) {
            color += e.weight * environment(e.dir);
            continue;
        }
        Material m = scene.materials[hit.material];
        vec3 N = dot(e.dir, hit.normal) < 0.0 ? hit.normal : -hit.normal;
        color += e.weight * direct_light(hit, N, e.dir, m);
        vec3 w = e.weight * m.kr;
        if (e.depth < MAX_DEPTH && worth_it(m.kr, w) && top < STACK_SIZE) {
            vec3 R = e.dir - 2.0 * dot(e.dir, N) * N;
            pending[top++] = Pending(offset_ray(hit.position, N, hit.error), normalize(R), w, e.depth + 1);
        }
    }
    return color;
}

// ----------------------------------------------------- end of your code --

// main() asks whether a ray tree was cut short: rays left on your stack.
bool tree_cut_short() { return top > 0; }

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
