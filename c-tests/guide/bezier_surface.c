/* A lit Bezier surface in the style of the OpenGL Programming Guide's
 * evaluator examples: a bicubic patch of 4x4 control points is defined with
 * glMap2f(GL_MAP2_VERTEX_3, ...), its normals come from GL_AUTO_NORMAL, and
 * glMapGrid2f/glEvalMesh2(GL_FILL) tessellate it into a 96x96 mesh, lit by
 * one local light with a specular highlight. The mesh is fine (the Guide
 * uses 20x20) because per-vertex colours are interpolated across each
 * quad along a diagonal the spec leaves to the implementation: softgl
 * draws the QUAD_STRIP loops of GL 1.5 section 5.1, Mesa draws
 * glEvalMesh2 as triangle strips, the other diagonal; at 20x20 that moves
 * 1.8% of the pixels by more than 2 steps, at 96x96 0.03%. 256x256,
 * glOrtho(-4, 4, ...). GUIDE_USE_LIST=1 draws the frame from a display
 * list. Writes the picture to argv[1].
 */
#include "guide.h"

#define SIZE 256
#define GRID 96

static const GLfloat ctrlpoints[4][4][3] = {
    {{-1.5f, -1.5f, 4.0f}, {-0.5f, -1.5f, 2.0f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 2.0f}},
    {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 3.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
    {{-1.5f, 0.5f, 4.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 3.0f}, {1.5f, 0.5f, 4.0f}},
    {{-1.5f, 1.5f, -2.0f}, {-0.5f, 1.5f, -2.0f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}},
};

static void init_lights(void)
{
    const GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    const GLfloat position[] = {0.0f, 0.0f, 2.0f, 1.0f};
    const GLfloat diffuse[] = {0.6f, 0.6f, 0.6f, 1.0f};
    const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat shininess[] = {50.0f};

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
}

static void draw(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(85.0f, 1.0f, 1.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, GRID, 0, GRID);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Scene scene;
    GLint order[2];

    if (!scene_open(&scene, argc, argv, SIZE, SIZE))
        return 1;

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &ctrlpoints[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(GRID, 0.0f, 1.0f, GRID, 0.0f, 1.0f);
    init_lights();

    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
    printf("order: %d x %d\n", order[0], order[1]);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    guide_frame(draw);
    return scene_close(&scene);
}
