/* Smooth-shaded 50k-triangle mesh, per-vertex colours
 *
 * The wavy height field of height_field.h (at least PARAM triangles,
 * 50,000 by default) drawn with one glDrawElements(GL_TRIANGLES,
 * GL_UNSIGNED_INT) over vertex and colour arrays. The colour of each vertex
 * is a diffuse shade from two fixed directional lights computed here in C,
 * so this measures the vertex and raster work of a mesh without GL's
 * lighting; lit_mesh.c is the same mesh lit by GL.
 */
#define BENCH_PARAM_DEFAULT 50000
#include "bench.h"
#include "height_field.h"

typedef struct Mesh {
    GLsizei index_count;
    GLfloat *xyz;
    GLubyte *rgba;
    GLuint *indices;
} Mesh;

static GLubyte shade(GLfloat base, GLfloat d1, GLfloat d2)
{
    GLfloat v = base * (0.15f + 0.65f * d1 + 0.35f * d2);
    if (v > 1.0f) {
        v = 1.0f;
    }
    return (GLubyte)(v * 255.0f + 0.5f);
}

static int scene_init(Bench *b)
{
    Mesh *m = (Mesh *)calloc(1, sizeof *m);
    long want = b->param > 0 ? b->param : BENCH_PARAM_DEFAULT;
    int n = grid_side(want);
    int i, j;
    size_t v = 0, k = 0;
    const GLfloat l1[3] = {-0.45f, 0.80f, 0.40f}; /* unit-ish light directions */
    const GLfloat l2[3] = {0.70f, 0.50f, -0.51f};
    if (!m) {
        return 0;
    }
    m->xyz = (GLfloat *)malloc(sizeof(GLfloat) * 3 * (size_t)(n + 1) * (size_t)(n + 1));
    m->rgba = (GLubyte *)malloc(4 * (size_t)(n + 1) * (size_t)(n + 1));
    m->indices = (GLuint *)malloc(sizeof(GLuint) * 6 * (size_t)n * (size_t)n);
    if (!m->xyz || !m->rgba || !m->indices) {
        return 0;
    }
    for (j = 0; j <= n; j++) {
        for (i = 0; i <= n; i++) {
            GLfloat nrm[3], len, d1, d2, y;
            grid_vertex(n, i, j, m->xyz + 3 * v, nrm);
            y = m->xyz[3 * v + 1];
            len = sqrtf(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
            d1 = (nrm[0] * l1[0] + nrm[1] * l1[1] + nrm[2] * l1[2]) / len;
            d2 = (nrm[0] * l2[0] + nrm[1] * l2[1] + nrm[2] * l2[2]) / len;
            d1 = d1 > 0.0f ? d1 : 0.0f;
            d2 = d2 > 0.0f ? d2 : 0.0f;
            m->rgba[4 * v + 0] = shade(0.95f, d1, d2);
            m->rgba[4 * v + 1] = shade(0.55f + 0.4f * (y + 0.17f), d1, d2);
            m->rgba[4 * v + 2] = shade(0.35f, d1, d2);
            m->rgba[4 * v + 3] = 255;
            v++;
        }
    }
    k = grid_indices(n, m->indices);
    m->index_count = (GLsizei)k;
    b->data = m;

    height_field_view(b);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->xyz);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, m->rgba);
    bench_work("triangles", (double)k / 3.0);
    return 1;
}

static void scene_frame(Bench *b)
{
    Mesh *m = (Mesh *)b->data;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, m->index_count, GL_UNSIGNED_INT, m->indices);
}

static void scene_free(Bench *b)
{
    Mesh *m = (Mesh *)b->data;
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    if (m) {
        free(m->xyz);
        free(m->rgba);
        free(m->indices);
        free(m);
    }
}
