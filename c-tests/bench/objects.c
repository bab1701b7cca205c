/* 10,000 small objects, each under its own matrix in its own glBegin/glEnd
 *
 * The shape of much legacy immediate-mode code: per object, glPushMatrix,
 * glTranslatef and glRotatef to place it, glColor3ub, one glBegin(GL_QUADS)
 * block of a square of 8 x 8 world units, glPopMatrix. b->param objects
 * (10,000 by default) at random places, angles and depths in a fixed
 * 1024 x 1024 world mapped onto the viewport by glOrtho(0,1024,0,1024,-1,1),
 * depth test GL_LESS, smooth shading (one colour per object). Each frame
 * clears colour and depth. What it measures is mostly what a draw costs
 * beyond its pixels. Pixels: 64 world units per object, scaled to the
 * viewport.
 */
#define BENCH_PARAM_DEFAULT 10000
#include "bench.h"

typedef struct Object {
    GLfloat x, y, z, angle;
    GLubyte rgb[3];
} Object;

static int scene_init(Bench *b)
{
    Object *o;
    long i;
    if (b->param <= 0) {
        return 0;
    }
    o = (Object *)malloc(sizeof *o * (size_t)b->param);
    if (!o) {
        return 0;
    }
    b->data = o;
    for (i = 0; i < b->param; i++) {
        o[i].x = 8.0f + 1008.0f * bench_random();
        o[i].y = 8.0f + 1008.0f * bench_random();
        o[i].z = 1.8f * bench_random() - 0.9f;
        o[i].angle = 90.0f * bench_random();
        o[i].rgb[0] = (GLubyte)(40 + 215 * bench_random());
        o[i].rgb[1] = (GLubyte)(40 + 215 * bench_random());
        o[i].rgb[2] = (GLubyte)(40 + 215 * bench_random());
    }
    bench_small_shapes_world();
    bench_work("pixels", 64.0 * (double)b->param * ((double)b->width * b->height) / (1024.0 * 1024.0));
    bench_work("triangles", 2.0 * (double)b->param);
    return 1;
}

static void scene_frame(Bench *b)
{
    const Object *o = (const Object *)b->data;
    long i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < b->param; i++) {
        glPushMatrix();
        glTranslatef(o[i].x, o[i].y, 0.0f);
        glRotatef(o[i].angle, 0.0f, 0.0f, 1.0f);
        glColor3ubv(o[i].rgb);
        glBegin(GL_QUADS);
        glVertex3f(-4.0f, -4.0f, o[i].z);
        glVertex3f(4.0f, -4.0f, o[i].z);
        glVertex3f(4.0f, 4.0f, o[i].z);
        glVertex3f(-4.0f, 4.0f, o[i].z);
        glEnd();
        glPopMatrix();
    }
}

static void scene_free(Bench *b)
{
    free(b->data);
}
