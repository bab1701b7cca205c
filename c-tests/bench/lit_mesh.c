/* Lit mesh of >= 50,000 triangles with two lights
 *
 * The wavy height field of mesh_colour.c (at least PARAM triangles, 50,000
 * by default, in the same perspective view), drawn with one
 * glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT) over vertex and normal
 * arrays and lit by GL: a white directional light and a warm positional
 * light with quadratic attenuation, an orange-brown material with a
 * specular highlight (shininess 24), GL_NORMALIZE on, smooth shading, depth
 * test GL_LESS.
 */
#define BENCH_PARAM_DEFAULT 50000
#include "bench.h"
#include "height_field.h"

typedef struct Mesh {
    GLsizei index_count;
    GLfloat *xyz;
    GLfloat *normal;
    GLuint *indices;
} Mesh;

static void lights(void)
{
    const GLfloat dir[4] = {-0.45f, 0.80f, 0.40f, 0.0f};
    const GLfloat white[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    const GLfloat pos[4] = {0.6f, 0.5f, -0.3f, 1.0f};
    const GLfloat warm[4] = {0.9f, 0.6f, 0.3f, 1.0f};
    const GLfloat ambient[4] = {0.12f, 0.12f, 0.15f, 1.0f};
    const GLfloat diffuse[4] = {0.95f, 0.6f, 0.35f, 1.0f};
    const GLfloat specular[4] = {0.5f, 0.5f, 0.45f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.8f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
}

static int scene_init(Bench *b)
{
    Mesh *m = (Mesh *)calloc(1, sizeof *m);
    long want = b->param > 0 ? b->param : BENCH_PARAM_DEFAULT;
    int n = grid_side(want);
    int i, j;
    size_t v = 0, k = 0;
    if (!m) {
        return 0;
    }
    m->xyz = (GLfloat *)malloc(sizeof(GLfloat) * 3 * (size_t)(n + 1) * (size_t)(n + 1));
    m->normal = (GLfloat *)malloc(sizeof(GLfloat) * 3 * (size_t)(n + 1) * (size_t)(n + 1));
    m->indices = (GLuint *)malloc(sizeof(GLuint) * 6 * (size_t)n * (size_t)n);
    if (!m->xyz || !m->normal || !m->indices) {
        return 0;
    }
    for (j = 0; j <= n; j++) {
        for (i = 0; i <= n; i++) {
            /* Normals unnormalised on purpose: GL_NORMALIZE does it. */
            grid_vertex(n, i, j, m->xyz + 3 * v, m->normal + 3 * v);
            v++;
        }
    }
    k = grid_indices(n, m->indices);
    m->index_count = (GLsizei)k;
    b->data = m;

    height_field_view(b);
    lights(); /* positions are taken through the modelview of this moment */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->xyz);
    glNormalPointer(GL_FLOAT, 0, m->normal);
    bench_work("triangles", (double)k / 3.0);
    return glGetError() == GL_NO_ERROR;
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
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    if (m) {
        free(m->xyz);
        free(m->normal);
        free(m->indices);
        free(m);
    }
}
