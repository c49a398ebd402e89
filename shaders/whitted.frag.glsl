// whitted: a Whitted ray tracer in one fragment shader.
// The host prepends #version and the scene's #defines, then resolves the
// #include lines below (app/gl/shader_source.cpp). This is the one place
// the stages' order is written: each holds what one exercise of the course
// asks a student to write (shaders/exercises/, docs/exercises.md), and each
// may call any stage, before or after it: lib/prelude.glsl declares them all.
//
// The hook: an exercise's file holds its stage, then includes this file
// once. Before its code it defines WHITTED_OWN_<STAGE> for every stage it
// brings (the names below), and the tracer then leaves its own out; the
// host puts lib/prelude.glsl in front of such a file, so the stage's code
// sees the scene and the types (docs/extending-the-shader.md).

#include "lib/prelude.glsl"      // scene block, Ray/Hit, stats, prototypes
#include "lib/sphere.glsl"       // WHITTED_OWN_SPHERE       hit_sphere_surface()        (exercise 1)
#include "lib/checker.glsl"      // WHITTED_OWN_CHECKER      the checkerboard floor      (exercise 4)
#include "lib/shell.glsl"        // WHITTED_OWN_SHELL        a hollow sphere's inside    (exercise 7)
#include "lib/bvh.glsl"          // WHITTED_OWN_BVH          the sphere hierarchy's boxes (many spheres)
#include "lib/closest_hit.glsl"  // WHITTED_OWN_CLOSEST_HIT  the closest surface         (exercise 1)
#include "lib/shadow.glsl"       // WHITTED_OWN_SHADOW       shadow rays: S_l            (exercise 3)
#include "lib/panorama.glsl"     // WHITTED_OWN_PANORAMA     bilinear panorama texels
#include "lib/environment.glsl"  // WHITTED_OWN_ENVIRONMENT  the panorama or background  (exercise 4)
#include "lib/shade.glsl"        // WHITTED_OWN_SHADE        Phong direct light I_D      (exercise 2;
                                 //   WHITTED_HEADLIGHT: exercise 1's lamp on the camera instead)
#include "lib/refraction.glsl"   // WHITTED_OWN_REFRACTION   Snell's law, the indices    (exercise 6)
#include "lib/trace.glsl"        // WHITTED_OWN_TRACE        trace(ray, mu) on a stack   (exercises 5, 6)
#include "lib/camera.glsl"       // WHITTED_OWN_CAMERA       the primary ray             (exercise 1)
#include "lib/main.glsl"         // WHITTED_OWN_SAMPLE_POSITION, WHITTED_OWN_MAIN
                                 //   the aa x aa samples of a pixel                     (exercise 8)
