// The spec's pinhole camera: the primary ray through a point of the image.

#ifndef WHITTED_OWN_CAMERA  // an exercise's file may bring its own (whitted.frag.glsl)

// (pixel.x, pixel.y) is the sample position in pixels, x to the right, y down
// from the top row; the image plane spans ndc -1..1 on both axes.
Ray primary_ray(vec2 pixel) {
    vec2 ndc = vec2(2.0 * pixel.x / float(u_image_size.x) - 1.0, 1.0 - 2.0 * pixel.y / float(u_image_size.y));
    vec3 dir = scene.cam_forward.xyz + ndc.x * scene.cam_right.xyz + ndc.y * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, normalize(dir));  // 0: positions are camera-relative
}
void whitted_library_camera() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_CAMERA
