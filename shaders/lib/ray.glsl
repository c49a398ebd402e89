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
    float scale;       // magnitude of the numbers `position` came from (sizes the offset)
};

// Normalises v, or returns `fallback` when v has no direction: normalize(0)
// is NaN on real drivers, and a NaN never leaves a pixel again.
vec3 safe_normalize(vec3 v, vec3 fallback) {
    float len2 = dot(v, v);
    return len2 > 1e-30 ? v * inversesqrt(len2) : fallback;
}

// Moves a point off a surface along n (the side the new ray leaves on) by an
// amount that scales with the numbers the point was computed from: a fixed
// epsilon is too small far from the origin and too big in a tiny scene.
// `scale` is that magnitude (|o| + t, or |centre| + radius); the error of p
// is a few units of 2^-24 of it, and 256 of them clear it with room to spare
// (the integer-ulp idea of Waechter and Binder, Ray Tracing Gems ch. 6, with
// the error bound in place of their fixed offset near the origin, which is
// 1.5% of the radius in a scene scaled by 1e-3).
vec3 offset_ray(vec3 p, vec3 n, float scale) {
#if NAIVE_NUMERICS
    return p + 1e-4 * n;  // the textbook epsilon, right only near scale 1
#endif
    float magnitude = max(scale, max(abs(p.x), max(abs(p.y), abs(p.z))));
    return p + n * max(256.0 * 5.9604645e-8 * magnitude, 1e-30);  // 1e-30: never a denormal
}

bool any_positive(vec3 c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }
float max3(vec3 c) { return max(c.r, max(c.g, c.b)); }
