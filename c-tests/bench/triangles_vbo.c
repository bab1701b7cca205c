/* 100,000 small triangles from a vertex buffer object
 *
 * The soup and state of triangles.h, uploaded once at set-up into one
 * GL_STATIC_DRAW buffer (positions, then colours); each frame clears colour
 * and depth and draws it with one glDrawArrays(GL_TRIANGLES) from buffer
 * offsets. PARAM is the triangle count.
 */
#define BENCH_PARAM_DEFAULT 100000
#define GL_GLEXT_PROTOTYPES
#include "bench.h"
#include "triangles.h"

static GLuint buffer;

static int scene_init(Bench *b)
{
    Triangles *t;
    GLsizeiptr xyz_bytes, rgba_bytes;
    if (!triangles_init(b)) {
        return 0;
    }
    t = (Triangles *)b->data;
    xyz_bytes = (GLsizeiptr)(sizeof(GLfloat) * 9 * (size_t)t->count);
    rgba_bytes = (GLsizeiptr)(12 * (size_t)t->count);
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, xyz_bytes + rgba_bytes, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, xyz_bytes, t->xyz);
    glBufferSubData(GL_ARRAY_BUFFER, xyz_bytes, rgba_bytes, t->rgba);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, (const GLvoid *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const GLvoid *)(size_t)xyz_bytes);
    return glGetError() == GL_NO_ERROR;
}

static void scene_frame(Bench *b)
{
    Triangles *t = (Triangles *)b->data;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, (GLsizei)(3 * t->count));
}

static void scene_free(Bench *b)
{
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &buffer);
    triangles_free(b);
}
