// Ray statistics (whitted render --stats): one counter per kind of ray, in
// a storage buffer the host zeroes before the frame and reads after it.
// Compiled in only when asked for: the atomics cost time.

const int RAYS_PRIMARY = 0;
const int RAYS_SHADOW = 1;
const int RAYS_REFLECTED = 2;     // along R, including those carrying a TIR weight
const int RAYS_TRANSMITTED = 3;   // refracted
const int RAYS_TIR = 4;           // transmissions turned into R by total internal reflection
const int RAYS_SKIPPED = 5;       // not traced: weight below min_weight

#if COUNT_RAYS
layout(std430, binding = 1) buffer RayCounters {
    uint ray_counts[6];
};
#define COUNT_RAY(kind) atomicAdd(ray_counts[kind], 1u)
#else
#define COUNT_RAY(kind)
#endif
