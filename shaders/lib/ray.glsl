// Rays, hits and the small numerical helpers every stage shares.

const float PI = 3.14159265358979;

struct Ray {
    vec3 origin;
    vec3 dir;  // unit length
};

struct Hit {
    float t;           // distance along the ray
    vec3 position;     // on the surface (snapped to it where we can)
    vec3 normal;       // geometric normal Ng, unit, away from the sphere centre (+y on the board)
    int material;
    float ior_outside; // index on the side Ng points to
    float ior_inside;  // index on the other side
};

// Normalises v, or returns `fallback` when v has no direction: normalize(0)
// is NaN on real drivers, and a NaN never leaves a pixel again.
vec3 safe_normalize(vec3 v, vec3 fallback) {
    float len2 = dot(v, v);
    return len2 > 1e-30 ? v * inversesqrt(len2) : fallback;
}

// Moves a point off a surface along n (the side the new ray leaves on) by an
// amount that scales with the point's coordinates: a fixed epsilon is too
// small far from the origin and too big for tiny scenes. This is the
// integer-ulp offset of Waechter and Binder (Ray Tracing Gems, ch. 6): 256
// ulps per unit of n, and a fixed 1/65536 near zero, where ulps are tiny
// (and where llvmpipe flushes denormals to zero).
vec3 offset_ray(vec3 p, vec3 n) {
#if NAIVE_NUMERICS
    return p + 1e-4 * n;  // the textbook epsilon, right only near scale 1
#endif
    const float ORIGIN = 1.0 / 32.0;
    const float FLOAT_SCALE = 1.0 / 65536.0;
    const float INT_SCALE = 256.0;
    ivec3 of_i = ivec3(INT_SCALE * n);
    vec3 p_i = vec3(intBitsToFloat(floatBitsToInt(p.x) + (p.x < 0.0 ? -of_i.x : of_i.x)),
                    intBitsToFloat(floatBitsToInt(p.y) + (p.y < 0.0 ? -of_i.y : of_i.y)),
                    intBitsToFloat(floatBitsToInt(p.z) + (p.z < 0.0 ? -of_i.z : of_i.z)));
    return vec3(abs(p.x) < ORIGIN ? p.x + FLOAT_SCALE * n.x : p_i.x,
                abs(p.y) < ORIGIN ? p.y + FLOAT_SCALE * n.y : p_i.y,
                abs(p.z) < ORIGIN ? p.z + FLOAT_SCALE * n.z : p_i.z);
}

bool any_positive(vec3 c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }
float max3(vec3 c) { return max(c.r, max(c.g, c.b)); }
