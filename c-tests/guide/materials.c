/* Materials in the style of the OpenGL Programming Guide's material
 * example: a 4 x 3 grid of lit spheres, each with its own glMaterial.
 *
 *   rows (bottom to top):  no ambient reflectance; grey ambient;
 *                          coloured ambient (a warm yellow)
 *   columns (left to right): diffuse only; diffuse + specular, shininess 8;
 *                          diffuse + specular, shininess 96;
 *                          diffuse + emission
 *
 * Two lights: LIGHT0 white and directional from the upper left front,
 * LIGHT1 a dim blue positional light to the lower right. The global
 * ambient is 0.3 grey, so the ambient rows show on the spheres' dark
 * sides. Each sphere is the unit sphere scaled by 0.8 with glScalef, so
 * its normals reach lighting at length 0.8 and GL_NORMALIZE restores them.
 * 320x240, glOrtho(0, 8, 0, 6, -10, 10): sphere (col, row) is centred at
 * (1 + 2 col, 1 + 2 row). GUIDE_USE_LIST=1 draws the frame from a display
 * list. Writes the picture to argv[1].
 */
#include "guide.h"

#define WIDTH 320
#define HEIGHT 240

static const GLfloat no_mat[] = {0.0f, 0.0f, 0.0f, 1.0f};
static const GLfloat grey_ambient[] = {0.5f, 0.5f, 0.5f, 1.0f};
static const GLfloat warm_ambient[] = {0.7f, 0.6f, 0.2f, 1.0f};
static const GLfloat diffuse[] = {0.2f, 0.5f, 0.8f, 1.0f};
static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
static const GLfloat emission[] = {0.35f, 0.1f, 0.1f, 1.0f};

static void ball(int col, int row)
{
    const GLfloat *ambient = row == 0 ? no_mat : row == 1 ? grey_ambient : warm_ambient;

    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, col == 1 || col == 2 ? specular : no_mat);
    glMaterialf(GL_FRONT, GL_SHININESS, col == 1 ? 8.0f : col == 2 ? 96.0f : 0.0f);
    glMaterialfv(GL_FRONT, GL_EMISSION, col == 3 ? emission : no_mat);

    glPushMatrix();
    glTranslatef(1.0f + 2.0f * (GLfloat)col, 1.0f + 2.0f * (GLfloat)row, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    guide_sphere(40, 20);
    glPopMatrix();
}

static void draw(void)
{
    int row, col;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (row = 0; row < 3; row++) {
        for (col = 0; col < 4; col++) {
            ball(col, row);
        }
    }
}

int main(int argc, char **argv)
{
    Scene scene;
    const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat light0_position[] = {-1.0f, 1.0f, 1.0f, 0.0f};
    const GLfloat blue[] = {0.1f, 0.15f, 0.4f, 1.0f};
    const GLfloat light1_position[] = {12.0f, -2.0f, 4.0f, 1.0f};
    const GLfloat global_ambient[] = {0.3f, 0.3f, 0.3f, 1.0f};

    if (!scene_open(&scene, argc, argv, WIDTH, HEIGHT))
        return 1;

    glClearColor(0.0f, 0.1f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 8.0, 0.0, 6.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_POSITION, light0_position);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_SPECULAR, blue);
    glLightfv(GL_LIGHT1, GL_POSITION, light1_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);

    guide_frame(draw);
    return scene_close(&scene);
}
