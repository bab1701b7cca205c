/* guide.h: what the Programming Guide gallery programs share.
 *
 * guide_frame(draw) draws one frame by calling draw(): directly, or, when
 * the environment sets GUIDE_USE_LIST=1, compiled into a display list
 * (glNewList(list, GL_COMPILE) ... glEndList) and then executed with
 * glCallList, so that a test can render both ways and require the same
 * bytes. It prints "frame: direct" or "frame: display list". draw() may
 * call lists made beforehand, but must not make lists itself (glNewList
 * inside a list being compiled is an error).
 *
 * guide_sphere(slices, stacks) draws the unit sphere centred on the
 * origin as quad strips, each vertex with its outward unit normal.
 */
#ifndef GUIDE_H
#define GUIDE_H

#include <math.h>

#include "../common/scene.h"

static inline int guide_use_list(void)
{
    const char *v = getenv("GUIDE_USE_LIST");
    return v != NULL && strcmp(v, "1") == 0;
}

static inline void guide_frame(void (*draw)(void))
{
    GLuint list;

    if (!guide_use_list()) {
        printf("frame: direct\n");
        draw();
        return;
    }
    printf("frame: display list\n");
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw();
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
}

static inline void guide_sphere(int slices, int stacks)
{
    const GLfloat pi = 3.14159265358979f;
    int stack, slice, k;

    for (stack = 0; stack < stacks; stack++) {
        glBegin(GL_QUAD_STRIP);
        for (slice = 0; slice <= slices; slice++) {
            for (k = 0; k < 2; k++) {
                GLfloat theta = pi * (GLfloat)(stack + k) / (GLfloat)stacks;
                GLfloat phi = 2.0f * pi * (GLfloat)slice / (GLfloat)slices;
                GLfloat x = sinf(theta) * sinf(phi);
                GLfloat y = cosf(theta);
                GLfloat z = sinf(theta) * cosf(phi);
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

#endif
