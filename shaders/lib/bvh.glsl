// The sphere hierarchy (USE_BVH, many spheres): a bounding volume hierarchy
// the host builds (app/gl/sphere_bvh.cpp) in two buffer textures. This file
// holds the walk; closest_hit.glsl and shadow.glsl test the leaves it yields.

#ifndef WHITTED_OWN_BVH  // an exercise's file may bring its own (whitted.frag.glsl)

#if USE_BVH
// Deep enough for any tree the host builds (kBvhMaxDepth + 2): a depth-first
// walk keeps at most one pending sibling per level.
const int BVH_STACK_SIZE = 32;

// Sphere i of the hierarchy's buffer: (centre, radius), (inner radius, material).
Sphere bvh_sphere(int i) {
    vec4 a = texelFetch(u_bvh_spheres, 2 * i), b = texelFetch(u_bvh_spheres, 2 * i + 1);
    return Sphere(a.xyz, a.w, b.x, int(b.y));
}

// 1 / d for the slab test, with components of 0 made tiny instead: then no
// 0 * inf = NaN can arise, and a ray parallel to a slab is in it or not.
vec3 bvh_inverse_dir(vec3 d) { return 1.0 / mix(d, vec3(1e-30), lessThan(abs(d), vec3(1e-30))); }

// Whether the segment (0, t_max) of the ray meets the box.
bool hit_box(vec3 origin, vec3 inv_dir, vec3 lo, vec3 hi, float t_max) {
    vec3 t0 = (lo - origin) * inv_dir, t1 = (hi - origin) * inv_dir;
    vec3 t_near = min(t0, t1), t_far = max(t0, t1);
    return max(max(t_near.x, t_near.y), max(t_near.z, 0.0)) <= min(min(t_far.x, t_far.y), min(t_far.z, t_max));
}

// The walk's pending nodes: global, like trace()'s stack, so no call copies them.
int bvh_stack[BVH_STACK_SIZE];
int bvh_top = 0;

void bvh_begin() {
    bvh_top = 0;
    bvh_stack[bvh_top++] = 0;  // the root
}

// The next leaf whose box meets the segment (0, t_max) of the ray, depth
// first: its spheres are first .. first + count - 1. False when none is left.
// t_max may shrink between calls (the closest hit so far).
bool bvh_next_leaf(Ray ray, vec3 inv_dir, float t_max, out int first, out int count) {
    while (bvh_top > 0) {
        int node = bvh_stack[--bvh_top];
        vec4 lo = texelFetch(u_bvh_nodes, 2 * node), hi = texelFetch(u_bvh_nodes, 2 * node + 1);
        if (!hit_box(ray.origin, inv_dir, lo.xyz, hi.xyz, t_max)) continue;
        first = int(lo.w);
        count = int(hi.w);
        if (count > 0) return true;
        bvh_stack[bvh_top++] = first + 1;  // an inner node: its two children
        bvh_stack[bvh_top++] = first;
    }
    first = count = 0;
    return false;
}
#endif
void whitted_library_bvh() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_BVH
