/* triangles.h: the small-triangle soup shared by the triangle scenes.
 *
 * b->param triangles (the scene files default it to 100,000), from bench_random(), in a fixed
 * 1024 x 1024 world mapped onto the viewport by glOrtho(0,1024,0,1024,-1,1),
 * so a bigger viewport renders the same picture with more pixels. Each is a
 * right triangle of area 10..50 world units (pixels at 1024 x 1024) with
 * legs in the ratio 1:2..2:1, rotated at random, of either winding (no
 * culling), at a random depth with a small tilt, and a random opaque colour
 * per vertex, smooth shaded, depth test GL_LESS. Vertices are packed as
 * 3 floats (x, y, z) and 4 bytes (RGBA) per vertex, three per triangle.
 */
#ifndef TRIANGLES_H
#define TRIANGLES_H

#include <math.h>

typedef struct Triangles {
    long count;
    GLfloat *xyz;    /* 9 per triangle */
    GLubyte *rgba;   /* 12 per triangle */
} Triangles;

static int triangles_init(Bench *b)
{
    Triangles *t = (Triangles *)calloc(1, sizeof *t);
    long i;
    int k;
    if (!t || b->param <= 0) {
        return 0;
    }
    t->count = b->param;
    t->xyz = (GLfloat *)malloc(sizeof(GLfloat) * 9 * (size_t)t->count);
    t->rgba = (GLubyte *)malloc(12 * (size_t)t->count);
    if (!t->xyz || !t->rgba) {
        return 0;
    }
    for (i = 0; i < t->count; i++) {
        GLfloat area = 10.0f + 40.0f * bench_random();
        GLfloat ratio = powf(2.0f, 2.0f * bench_random() - 1.0f);
        GLfloat a = sqrtf(2.0f * area * ratio);
        GLfloat c = sqrtf(2.0f * area / ratio);
        GLfloat angle = 6.2831853f * bench_random();
        GLfloat ux = cosf(angle), uy = sinf(angle);
        GLfloat x = 1024.0f * bench_random();
        GLfloat y = 1024.0f * bench_random();
        GLfloat z = 1.8f * bench_random() - 0.9f;
        GLfloat flip = bench_random() < 0.5f ? -1.0f : 1.0f;
        GLfloat *v = t->xyz + 9 * i;
        v[0] = x;                  v[1] = y;                  v[2] = z;
        v[3] = x + a * ux;         v[4] = y + a * uy;         v[5] = z + 0.02f * bench_random();
        v[6] = x - flip * c * uy;  v[7] = y + flip * c * ux;  v[8] = z - 0.02f * bench_random();
        for (k = 0; k < 12; k++) {
            t->rgba[12 * i + k] = (k % 4 == 3) ? 255 : (GLubyte)(256.0f * bench_random());
        }
    }
    b->data = t;

    bench_small_shapes_world();
    bench_work("triangles", (double)t->count);
    return 1;
}

static void triangles_free(Bench *b)
{
    Triangles *t = (Triangles *)b->data;
    if (t) {
        free(t->xyz);
        free(t->rgba);
        free(t);
    }
}

#endif
