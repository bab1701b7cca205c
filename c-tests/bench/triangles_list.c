/* 100,000 small triangles from a display list
 *
 * The soup and state of triangles.h, compiled once at set-up into one
 * display list as immediate mode (glBegin(GL_TRIANGLES), glColor4ubv and
 * glVertex3fv per vertex, glEnd); each frame clears colour and depth and
 * calls the list. PARAM is the triangle count.
 */
#define BENCH_PARAM_DEFAULT 100000
#include "bench.h"
#include "triangles.h"

static GLuint list;

static int scene_init(Bench *b)
{
    Triangles *t;
    long i;
    if (!triangles_init(b)) {
        return 0;
    }
    t = (Triangles *)b->data;
    list = glGenLists(1);
    if (list == 0) {
        return 0;
    }
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3 * t->count; i++) {
        glColor4ubv(t->rgba + 4 * i);
        glVertex3fv(t->xyz + 3 * i);
    }
    glEnd();
    glEndList();
    return glGetError() == GL_NO_ERROR;
}

static void scene_frame(Bench *b)
{
    (void)b;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(list);
}

static void scene_free(Bench *b)
{
    glDeleteLists(list, 1);
    triangles_free(b);
}
