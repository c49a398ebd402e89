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
#define WHITTED_OWN_TRACE

// ------------------------------------------------------------ your code --

const int STACK_SIZE = MAX_DEPTH + 1;  // enough: one pending ray per level
vec3 origins[STACK_SIZE];
vec3 dirs[STACK_SIZE];
vec3 weights[STACK_SIZE];
int depths[STACK_SIZE];
int top = 0;

void push_ray(vec3 o, vec3 d, vec3 w, int k) {
    origins[top] = o;
    dirs[top] = d;
    weights[top] = w;
    depths[top] = k;
    top += 1;
}

vec3 trace(Ray primary, float mu) {
    top = 0;
    push_ray(primary.origin, primary.dir, vec3(1.0), 0);
    vec3 sum = vec3(0.0);
    bool done = false;
    for (int guard = 0; guard < 1000 && !done; ++guard) {
        if (top == 0) {
            done = true;
        } else {
            top -= 1;
            vec3 o = origins[top], d = dirs[top], w = weights[top];
            int k = depths[top];
            Hit hit;
            bool hit_something = closest_hit(Ray(o, d), hit);
            if (hit_something) {
                vec3 N = faceforward(hit.normal, d, hit.normal);   // -Ng unless d.Ng < 0
                Material m = scene.materials[hit.material];
                sum += w * direct_light(hit, N, d, m);
                vec3 kr = m.kr;
                vec3 wk = w * kr;
                if (k < MAX_DEPTH && (kr.r > 0.0 || kr.g > 0.0 || kr.b > 0.0) && max3(wk) >= scene.trace_params.x) {
                    vec3 R = d + 2.0 * dot(-d, N) * N;
                    push_ray(offset_ray(hit.position, N, hit.error), safe_normalize(R, N), wk, k + 1);
                }
            } else {
                sum += w * environment(d);
            }
        }
    }
    return sum;
}

// ----------------------------------------------------- end of your code --

// main() asks whether a ray tree was cut short: rays left on your stack.
bool tree_cut_short() { return top > 0; }

#include "whitted.frag.glsl"
