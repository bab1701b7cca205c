/* A spotlight in the style of the OpenGL Programming Guide's lighting
 * chapter: a floor (the plane y = 0, x and z in [-10, 10]) tessellated
 * into 80 x 80 cells of triangle strips, so that per-vertex lighting can
 * show the pool of light, is lit by one spotlight hanging 3 units above
 * the origin and pointing straight down: cutoff 40 degrees (a pool of
 * radius 3 tan 40 = 2.52 on the floor), exponent 10 (the pool fades
 * towards its rim, where it ends in a step of 0.766^10 = 0.07 of the
 * light), attenuation 1 / (0.4 + 0.1 d + 0.02 d^2). The light
 * has no ambient part, so outside the cone the floor shows the global
 * ambient alone; the light model has a local viewer, so the specular
 * highlight sits where the floor mirrors the light towards the eye (a
 * little nearer the viewer than the pool's centre).
 *
 * The eye is at (0, 5, 6) looking at the origin (the pool's centre is the
 * picture's centre), glFrustum(-1, 1, -1, 1, 1.5, 40). 256x256.
 * GUIDE_USE_LIST=1 draws the frame from a display list. Writes the picture
 * to argv[1].
 */
#include "guide.h"

#define SIZE 256
#define CELLS 80
#define HALF 10.0f

/* What gluLookAt(eye, centre, up = +y) multiplies onto the matrix. */
static void look_at(const GLfloat eye[3], const GLfloat centre[3])
{
    GLfloat f[3], s[3], u[3], m[16], len;
    int i;

    for (i = 0; i < 3; i++)
        f[i] = centre[i] - eye[i];
    len = sqrtf(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (i = 0; i < 3; i++)
        f[i] /= len;
    /* s = f x up, with up = (0, 1, 0) */
    s[0] = -f[2];
    s[1] = 0.0f;
    s[2] = f[0];
    len = sqrtf(s[0] * s[0] + s[2] * s[2]);
    s[0] /= len;
    s[2] /= len;
    /* u = s x f */
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    for (i = 0; i < 3; i++) {
        m[4 * i + 0] = s[i];
        m[4 * i + 1] = u[i];
        m[4 * i + 2] = -f[i];
        m[4 * i + 3] = 0.0f;
    }
    m[12] = m[13] = m[14] = 0.0f;
    m[15] = 1.0f;
    glMultMatrixf(m);
    glTranslatef(-eye[0], -eye[1], -eye[2]);
}

static void floor_mesh(void)
{
    const GLfloat step = 2.0f * HALF / CELLS;
    int i, j;

    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < CELLS; j++) {
        GLfloat z0 = -HALF + step * (GLfloat)j;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= CELLS; i++) {
            GLfloat x = -HALF + step * (GLfloat)i;
            glVertex3f(x, 0.0f, z0 + step);
            glVertex3f(x, 0.0f, z0);
        }
        glEnd();
    }
}

static void draw(void)
{
    const GLfloat eye[] = {0.0f, 5.0f, 6.0f};
    const GLfloat centre[] = {0.0f, 0.0f, 0.0f};
    const GLfloat position[] = {0.0f, 3.0f, 0.0f, 1.0f};
    const GLfloat direction[] = {0.0f, -1.0f, 0.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    look_at(eye, centre);
    /* Given under the viewing transformation: fixed in the world. */
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
    floor_mesh();
}

int main(int argc, char **argv)
{
    Scene scene;
    const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat warm[] = {1.0f, 0.95f, 0.8f, 1.0f};
    const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat global_ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
    const GLfloat floor_ambient[] = {0.6f, 0.6f, 0.7f, 1.0f};
    const GLfloat floor_diffuse[] = {0.7f, 0.7f, 0.75f, 1.0f};
    const GLfloat floor_specular[] = {0.5f, 0.5f, 0.5f, 1.0f};

    if (!scene_open(&scene, argc, argv, SIZE, SIZE))
        return 1;

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 40.0);
    glMatrixMode(GL_MODELVIEW);

    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.4f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glMaterialfv(GL_FRONT, GL_AMBIENT, floor_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, floor_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, floor_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    guide_frame(draw);
    return scene_close(&scene);
}
