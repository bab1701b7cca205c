/* scene.h: the hand-off between a test program and the Rust harness.
 *
 * A program calls scene_open() to get a current OSMesa context (RGBA,
 * GL_UNSIGNED_BYTE, 24 depth bits, 8 stencil bits) whose buffer is one panel
 * of the size it asks for, draws, and returns scene_close(). The picture is a
 * strip of `panels` panels side by side, each drawn in its own pass into the
 * same buffer with the same viewport: scene_end_panel() closes a pass and
 * copies the buffer into the strip (scene_close() closes the last one).
 * Closing a pass finishes rendering and checks that glGetError() is clean and
 * that glReadPixels() agrees with the OSMesa buffer. scene_close() writes the
 * strip as a binary PAM (P7, RGB_ALPHA, rows top to bottom) to the path given
 * as argv[1]. scene_open() prints "renderer: <GL_RENDERER>" on stdout. Exit
 * status 0 means an image was written and every check held; anything else is
 * a failure, explained on stderr.
 */
#ifndef SCENE_H
#define SCENE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

typedef struct Scene {
    OSMesaContext ctx;
    GLubyte *pixels;   /* the OSMesa colour buffer: one panel, rows bottom up */
    GLubyte *strip;    /* the picture: `panels` panels, rows bottom up */
    int width;         /* of one panel */
    int height;
    int panels;
    int panels_done;
    int status;        /* 0 while every check held */
    const char *out_path;
} Scene;

/* As scene_open_panels, with an accumulation buffer of accum_bits bits per
 * component (0: none). */
static inline int scene_open_accum(Scene *s, int argc, char **argv,
                                   int width, int height, int panels, int accum_bits)
{
    memset(s, 0, sizeof *s);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT.pam\n", argc > 0 ? argv[0] : "scene");
        return 0;
    }
    s->out_path = argv[1];
    s->width = width;
    s->height = height;
    s->panels = panels;
    s->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum_bits, NULL);
    if (!s->ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 0;
    }
    s->pixels = (GLubyte *)calloc((size_t)width * (size_t)height, 4);
    s->strip = (GLubyte *)calloc((size_t)width * (size_t)height * (size_t)panels, 4);
    if (!s->pixels || !s->strip) {
        fprintf(stderr, "out of memory\n");
        return 0;
    }
    if (!OSMesaMakeCurrent(s->ctx, s->pixels, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 0;
    }
    printf("renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    return 1;
}

static inline int scene_open_panels(Scene *s, int argc, char **argv,
                                    int width, int height, int panels)
{
    return scene_open_accum(s, argc, argv, width, height, panels, 0);
}

static inline int scene_open(Scene *s, int argc, char **argv, int width, int height)
{
    return scene_open_panels(s, argc, argv, width, height, 1);
}

static inline void scene_end_panel(Scene *s)
{
    GLenum err;
    GLubyte *readback;
    size_t row = (size_t)s->width * 4;
    size_t size = row * (size_t)s->height;
    int y;

    if (s->panels_done >= s->panels) {
        fprintf(stderr, "more panels drawn than the %d asked for\n", s->panels);
        s->status = 1;
        return;
    }
    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "panel %d: glGetError() = 0x%04x\n", s->panels_done, (unsigned)err);
        s->status = 1;
    }
    readback = (GLubyte *)malloc(size);
    if (readback) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, s->width, s->height, GL_RGBA, GL_UNSIGNED_BYTE, readback);
        if (memcmp(readback, s->pixels, size) != 0) {
            fprintf(stderr, "panel %d: glReadPixels disagrees with the OSMesa buffer\n",
                    s->panels_done);
            s->status = 1;
        }
        free(readback);
    }
    for (y = 0; y < s->height; y++) {
        memcpy(s->strip + ((size_t)y * (size_t)s->panels + (size_t)s->panels_done) * row,
               s->pixels + (size_t)y * row, row);
    }
    s->panels_done++;
}

/* Writes rows top to bottom; the strip holds them bottom up. */
static inline int scene_write_pam(const Scene *s)
{
    FILE *f = fopen(s->out_path, "wb");
    int y;
    int width = s->width * s->panels;
    size_t row = (size_t)width * 4;
    if (!f) {
        fprintf(stderr, "cannot open %s\n", s->out_path);
        return 0;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
            width, s->height);
    for (y = s->height - 1; y >= 0; y--) {
        if (fwrite(s->strip + (size_t)y * row, 1, row, f) != row) {
            fclose(f);
            fprintf(stderr, "short write to %s\n", s->out_path);
            return 0;
        }
    }
    return fclose(f) == 0;
}

static inline int scene_close(Scene *s)
{
    if (s->panels_done < s->panels) {
        scene_end_panel(s);
    }
    if (s->panels_done != s->panels) {
        fprintf(stderr, "%d of %d panels drawn\n", s->panels_done, s->panels);
        s->status = 1;
    }
    if (!scene_write_pam(s)) {
        s->status = 1;
    }
    OSMesaDestroyContext(s->ctx);
    free(s->pixels);
    free(s->strip);
    return s->status;
}

#endif
