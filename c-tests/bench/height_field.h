/* height_field.h: the wavy height field shared by the mesh scenes.
 *
 * A regular grid of n x n quads (two triangles each) over [-1, 1]^2 in x
 * and z, y = height_at(x, z), seen in perspective: glFrustum, tilted by
 * glRotatef, depth test GL_LESS, smooth shading. grid_side() picks n so the
 * mesh has at least the triangles asked for.
 */
#ifndef HEIGHT_FIELD_H
#define HEIGHT_FIELD_H

#include <math.h>

static GLfloat height_at(GLfloat x, GLfloat z)
{
    return 0.12f * sinf(5.0f * x) * cosf(4.0f * z) + 0.05f * sinf(11.0f * x + 7.0f * z);
}

/* Quads per side for at least `want` triangles. */
static int grid_side(long want)
{
    return (int)ceil(sqrt((double)want / 2.0));
}

/* Grid point (i, j) of an n-quad side: its position, and its normal from
 * central differences of the height, not normalised: (-dy/dx, 1, -dy/dz). */
static void grid_vertex(int n, int i, int j, GLfloat *xyz, GLfloat *normal)
{
    const GLfloat e = 1e-3f;
    GLfloat x = -1.0f + 2.0f * (GLfloat)i / (GLfloat)n;
    GLfloat z = -1.0f + 2.0f * (GLfloat)j / (GLfloat)n;
    xyz[0] = x;
    xyz[1] = height_at(x, z);
    xyz[2] = z;
    normal[0] = -(height_at(x + e, z) - height_at(x - e, z)) / (2.0f * e);
    normal[1] = 1.0f;
    normal[2] = -(height_at(x, z + e) - height_at(x, z - e)) / (2.0f * e);
}

/* The 6 n^2 triangle indices of the grid, row by row; returns the count. */
static size_t grid_indices(int n, GLuint *indices)
{
    size_t k = 0;
    int i, j;
    for (j = 0; j < n; j++) {
        for (i = 0; i < n; i++) {
            GLuint a = (GLuint)(j * (n + 1) + i);
            GLuint c = a + (GLuint)(n + 1);
            indices[k++] = a;
            indices[k++] = a + 1;
            indices[k++] = c + 1;
            indices[k++] = a;
            indices[k++] = c + 1;
            indices[k++] = c;
        }
    }
    return k;
}

/* The projection, the view and the depth, shading and clear state. */
static void height_field_view(Bench *b)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6 * b->height / b->width, 0.6 * b->height / b->width, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.1f, -2.4f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.15f, 0.2f, 0.3f, 1.0f);
    glClearDepth(1.0);
}

#endif
