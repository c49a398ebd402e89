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
    float error;       // bound on how far `position` may lie off the true surface, along `normal`
};

// Normalises v, or returns `fallback` when v has no direction: normalize(0)
// is NaN on real drivers, and a NaN never leaves a pixel again.
vec3 safe_normalize(vec3 v, vec3 fallback) {
    float len2 = dot(v, v);
    return len2 > 1e-30 ? v * inversesqrt(len2) : fallback;
}

// The unit roundoff of float, 2^-24: one rounding moves x by at most u |x|.
const float UNIT_ROUNDOFF = 5.9604645e-8;

// Moves a hit point off its surface along n, the geometric normal on the side
// the new ray travels to, by no more than the point's rounding error:
// `error` bounds how far p may lie from the true surface along the normal
// (pbrt's dot(|n|, pError), Pharr et al. 3e 3.9; the hit functions compute
// it), and u dot(|n|, |p|) covers the rounding of the addition itself, so
// the new origin is on the new ray's side of the surface and no farther.
// A bigger offset changes fates: near a rim it turns a refraction into a
// total internal reflection (scenes/stress/shell-rim.json).
vec3 offset_ray(vec3 p, vec3 n, float error) {
#if NAIVE_NUMERICS
    return p + 1e-4 * n;  // the textbook epsilon, right only near scale 1
#endif
    return p + n * (error + UNIT_ROUNDOFF * dot(abs(n), abs(p)));
}

bool any_positive(vec3 c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }
float max3(vec3 c) { return max(c.r, max(c.g, c.b)); }
