// whitted: a Whitted ray tracer in one fragment shader.
// The host prepends #version and the scene's #defines, then resolves the
// #include lines below (app/gl/shader_source.cpp). Each file may use only
// what the files before it define; each holds what one exercise of the
// course asks a student to write (shaders/exercises/, docs/exercises.md).

#include "lib/scene.glsl"        // the scene's uniform block
#include "lib/ray.glsl"          // Ray, Hit, offsets
#include "lib/stats.glsl"        // ray counters (render --stats)
#include "lib/sphere.glsl"       // ray-sphere roots                      (exercise 1)
#include "lib/checker.glsl"      // the checkerboard floor                (exercise 4)
#include "lib/shell.glsl"        // the inner surface of a hollow sphere  (exercise 7)
#include "lib/bvh.glsl"          // the sphere hierarchy's boxes (many spheres)
#include "lib/closest_hit.glsl"  // the closest surface along a ray       (exercise 1)
#include "lib/shadow.glsl"       // shadow rays: S_l                      (exercise 3)
#include "lib/panorama.glsl"     // bilinear panorama texels
#include "lib/environment.glsl"  // the panorama or background            (exercise 4)
#include "lib/shade.glsl"        // Phong direct light I_D                (exercise 2)
#include "lib/refraction.glsl"   // Snell's law, index tracking           (exercise 6)
#include "lib/trace.glsl"        // trace(ray, mu) on an explicit stack   (exercises 5, 6)
#include "lib/camera.glsl"       // the primary ray                       (exercise 1)
#include "lib/main.glsl"         // the aa x aa samples of a pixel        (exercise 8)
