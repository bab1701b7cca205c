/* Fog in the style of the OpenGL Programming Guide's fog example: a row
 * of six lit spheres recedes from the viewer, drawn five times, in five
 * horizontal bands of 320x80 (top to bottom):
 *
 *   0  no fog: the reference;
 *   1  GL_LINEAR depth fog, start 2, end 14;
 *   2  GL_EXP depth fog, density 0.15;
 *   3  GL_EXP2 depth fog, density 0.12;
 *   4  GL_LINEAR fog, start 0, end 10, from the fog coordinate
 *      (GL_FOG_COORD_SRC = GL_FOG_COORD): sphere i is given
 *      glFogCoordf(2 i), so its fog factor is 1 - i / 5 all over it and
 *      the last sphere is the fog colour.
 *
 * Depth fog takes c = |z_e| of each fragment. The fog colour (0.55, 0.6,
 * 0.7) is also the clear colour, so distant spheres fade into the
 * background. Sphere i (0..5) has radius 0.25 and centre (x_i, 0, z_i)
 * with z_i = -3 - 2 i, placed so that its centre projects to window
 * x = 40 + 48 i and the band's middle row. Each band has its own viewport
 * and glFrustum(-0.4, 0.4, -0.1, 0.1, 1, 30). 320x400. GUIDE_USE_LIST=1
 * draws the frame from a display list. Writes the picture to argv[1].
 */
#define GL_GLEXT_PROTOTYPES
#include "guide.h"

#define WIDTH 320
#define BAND 80
#define BANDS 5
#define BALLS 6

static void spheres(int fog_coord)
{
    int i;

    for (i = 0; i < BALLS; i++) {
        GLfloat z = -3.0f - 2.0f * (GLfloat)i;
        GLfloat ndc_x = -0.75f + 0.3f * (GLfloat)i;
        if (fog_coord)
            glFogCoordf(2.0f * (GLfloat)i);
        glPushMatrix();
        glTranslatef(ndc_x * 0.4f * -z, 0.0f, z);
        glScalef(0.25f, 0.25f, 0.25f);
        guide_sphere(32, 16);
        glPopMatrix();
    }
}

static void band(int k)
{
    glViewport(0, BAND * (BANDS - 1 - k), WIDTH, BAND);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    switch (k) {
    case 0:
        glDisable(GL_FOG);
        break;
    case 1:
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 2.0f);
        glFogf(GL_FOG_END, 14.0f);
        break;
    case 2:
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_EXP);
        glFogf(GL_FOG_DENSITY, 0.15f);
        break;
    case 3:
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_EXP2);
        glFogf(GL_FOG_DENSITY, 0.12f);
        break;
    default:
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0f);
        glFogf(GL_FOG_END, 10.0f);
        glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
        break;
    }
    spheres(k == 4);
}

static void draw(void)
{
    int k;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (k = 0; k < BANDS; k++)
        band(k);
}

int main(int argc, char **argv)
{
    Scene scene;
    const GLfloat fog_colour[] = {0.55f, 0.6f, 0.7f, 1.0f};
    const GLfloat light_position[] = {-1.0f, 2.0f, 3.0f, 0.0f};
    const GLfloat ambient[] = {0.25f, 0.15f, 0.05f, 1.0f};
    const GLfloat diffuse[] = {0.9f, 0.5f, 0.15f, 1.0f};
    const GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};

    if (!scene_open(&scene, argc, argv, WIDTH, BAND * BANDS))
        return 1;

    glClearColor(fog_colour[0], fog_colour[1], fog_colour[2], fog_colour[3]);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.1, 0.1, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glHint(GL_FOG_HINT, GL_NICEST);

    guide_frame(draw);
    return scene_close(&scene);
}
