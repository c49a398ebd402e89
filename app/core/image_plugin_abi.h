/* The C interface between whitted and its OpenImageIO plugin
   (libwhitted_oiio.so, app/oiio_plugin/): OpenImageIO pulls in some 270
   shared libraries, half a second of start-up, so only this plugin links it
   and whitted opens it with dlopen when a file needs it. Plain C types, so
   that the two sides share no C++ library state. */
#ifndef WHITTED_IMAGE_PLUGIN_ABI_H
#define WHITTED_IMAGE_PLUGIN_ABI_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define WHITTED_IMAGE_PLUGIN_ABI 1

enum whitted_plugin_status {
    WHITTED_PLUGIN_OK = 0,
    WHITTED_PLUGIN_FAILED = 1,    /* err holds why */
    WHITTED_PLUGIN_TOO_LARGE = 2  /* *width and *height hold the declared size; nothing allocated */
};

struct whitted_image_plugin {
    int abi; /* WHITTED_IMAGE_PLUGIN_ABI */
    /* Reads the image at `path` as float RGB (grey replicated, further
       channels dropped), refusing more than max_pixels from the header
       before allocating. On OK, *rgb is width * height * 3 floats, freed
       with free_pixels. */
    int (*read_rgb)(const char* path, unsigned long long max_pixels, int* width, int* height, float** rgb, char* err,
                    size_t err_size);
    void (*free_pixels)(float* rgb);
    /* Draws `text` into the float RGB image (width x height) with its
       baseline's left end at (x, y), in the named font at `size` pixels. */
    int (*render_text)(float* rgb, int width, int height, int x, int y, const char* text, int size, const char* font,
                       const float color[3], char* err, size_t err_size);
};

/* The one symbol the plugin exports. */
typedef const struct whitted_image_plugin* (*whitted_image_plugin_fn)(void);
#define WHITTED_IMAGE_PLUGIN_SYMBOL "whitted_image_plugin_entry"

#ifdef __cplusplus
}
#endif

#endif
