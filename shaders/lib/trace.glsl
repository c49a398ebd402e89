// trace(ray, mu): the colour seen along a ray, as in the course,
//
//   I(P) = I_D(P) + kr I(reflected ray) + kt I(transmitted ray),
//
// without recursion (GLSL has none). Each pending ray carries its weight, the
// product of the kr and kt on its path; a popped ray adds weight * I_D, then
// pushes its transmitted child and goes on with its reflected one (which,
// pushed last, would be popped next). Depth first, a node at depth k leaves
// at most one sibling pending per level above it, so MAX_DEPTH + 1 entries
// always suffice: the stack cannot overflow.

#ifndef WHITTED_OWN_TRACE  // an exercise's file may bring its own (whitted.frag.glsl)

const int STACK_SIZE = MAX_DEPTH + 1;

// Every node has at most two children, so a tree has at most
// 2^(MAX_DEPTH + 1) - 1 rays. The loop below never stops at this bound, but
// with it the compiler cannot assume that the stack is empty after the loop,
// and fold away the check that tells main() a driver ended the loop early.
const int MAX_VISITS = MAX_DEPTH >= 30 ? 0x7fffffff : (2 << MAX_DEPTH) - 1;

// Whether a child ray of weight w gets traced: min_weight (like POV-Ray's
// adc_bailout) drops rays whose weight is below it in every channel.
bool worth_tracing(vec3 coefficient, vec3 w) {
    return any_positive(coefficient) && max3(w) >= scene.trace_params.x;
}

// The pending rays, one array per field: entry i is the ray
// (origins[i], dirs[i]) with its weight (the product of kr / kt from the
// primary ray to it), the index mus[i] of the medium it travels in, and its
// depth (0 for the primary ray). When every kr and kt of the scene is grey
// (GREY_WEIGHTS, set by the host), so is every weight, and one float of it
// is kept: each field costs llvmpipe a store and a load per lane.
vec3 origins[STACK_SIZE];
vec3 dirs[STACK_SIZE];
#if GREY_WEIGHTS
float weights[STACK_SIZE];
#define STACKED_WEIGHT(w) (w).x
#define UNSTACKED_WEIGHT(w) vec3(w)
#else
vec3 weights[STACK_SIZE];
#define STACKED_WEIGHT(w) (w)
#define UNSTACKED_WEIGHT(w) (w)
#endif
float mus[STACK_SIZE];
int depths[STACK_SIZE];
int top = 0;

void push(Ray ray, vec3 weight, float mu, int depth) {
    origins[top] = ray.origin;
    dirs[top] = ray.dir;
    weights[top] = STACKED_WEIGHT(weight);
    mus[top] = mu;
    depths[top] = depth;
    ++top;
}

// True while a reflected child is carried to the next iteration instead of
// pushed (main() counts it, like a non-empty stack, as a tree cut short).
bool carried = false;

// Whether the last trace() was cut short by the driver: rays still pending.
bool tree_cut_short() { return top > 0 || carried; }

vec3 trace(Ray primary, float mu) {
    top = 0;
    // The ray to trace next. The reflected child, which would be pushed last
    // and popped at once, is carried over in these variables instead: the
    // same order of visits, without a store to and a load from the stack
    // (arrays indexed per pixel, which llvmpipe's SIMD code scatters and
    // gathers lane by lane).
    Ray ray = primary;
    vec3 weight = vec3(1.0);
    float cur_mu = mu;
    int depth = 0;
    carried = true;
    vec3 color = vec3(0.0);

    for (int visits = 0; visits < MAX_VISITS && (carried || top > 0); ++visits) {
        if (!carried) {
            --top;
            ray = Ray(origins[top], dirs[top]);
            weight = UNSTACKED_WEIGHT(weights[top]);
            cur_mu = mus[top];
            depth = depths[top];
        }
        carried = false;
        vec3 d = ray.dir;
        Hit hit;
        if (!closest_hit(ray, hit)) {
            color += weight * environment(d);
            continue;
        }
        Material m = material_at(hit.material);
        bool entering = dot(d, hit.normal) < 0.0;
        vec3 N = entering ? hit.normal : -hit.normal;  // N faces the ray
        color += weight * direct_light(hit, N, d, m);

        if (depth >= MAX_DEPTH) continue;

        // Both children leave from here; at most one push (the transmitted
        // child), so top <= depth + 1.
        // Renormalised: a direction a little off unit length makes the next
        // hit's normal (l -/+ sqrt_disc d) / r a little off too, and inside a
        // thin shell, bouncing by total internal reflection, the two errors
        // feed each other until the colour explodes (seen at depth 10).
        vec3 reflected = safe_normalize(d - 2.0 * dot(d, N) * N, N);
        vec3 w_reflect = weight * m.kr;
        bool push_reflect = false;
#if HAS_REFLECTION
        push_reflect = worth_tracing(m.kr, w_reflect);
        if (!push_reflect && any_positive(m.kr)) COUNT_RAY(RAYS_SKIPPED);
#endif

#if HAS_TRANSMISSION
        vec3 w_transmit = weight * m.kt;
        if (worth_tracing(m.kt, w_transmit)) {
            float eta_i, eta_t;
            vec3 Nt, T;
            refraction_indices(hit, entering, cur_mu, eta_i, eta_t, Nt);
            if (refract_dir(d, Nt, eta_i, eta_t, T)) {
                // Leave on the side T goes to.
                vec3 side = dot(T, hit.normal) >= 0.0 ? hit.normal : -hit.normal;
                push(Ray(offset_ray(hit.position, side, hit.error), T), w_transmit, eta_t, depth + 1);
                COUNT_RAY(RAYS_TRANSMITTED);
            }
#if !MODEL_COURSE_TIR
            else if (push_reflect) {
                // Total internal reflection: the transmitted ray follows R in
                // the same medium. It is the same ray as the reflected one, so
                // trace it once with both weights.
                w_reflect += w_transmit;
                COUNT_RAY(RAYS_TIR);
            } else {
                w_reflect = w_transmit;
                push_reflect = true;
                COUNT_RAY(RAYS_TIR);
            }
#endif
        } else if (any_positive(m.kt)) {
            COUNT_RAY(RAYS_SKIPPED);
        }
#endif
        if (push_reflect) {
            ray = Ray(offset_ray(hit.position, N, hit.error), reflected);
            weight = w_reflect;
            depth = depth + 1;  // cur_mu: the reflected ray stays in the medium
            carried = true;
            COUNT_RAY(RAYS_REFLECTED);
        }
    }
    return color;
}
void whitted_library_trace() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_TRACE
