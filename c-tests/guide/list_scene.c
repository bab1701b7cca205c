/* A scene built from display lists, in the style of the OpenGL Programming
 * Guide's display-list chapter. glGenLists(9) gives nine consecutive
 * names, base + 0 ... base + 8:
 *
 *   CUBE    the unit cube centred on the origin, six GL_QUADS faces with
 *           their normals;
 *   RED, GREEN, BLUE, GOLD
 *           lists holding only glMaterialfv calls (ambient, diffuse,
 *           specular, shininess);
 *   STEP    a list holding only glTranslatef(2.5, 0, 0);
 *   BLOCK   glCallList(CUBE) between glPushMatrix/glPopMatrix after a
 *           glTranslatef lifting it onto the ground;
 *   TOWER   three BLOCKs, each 0.7 times the size of the one below
 *           (glScalef; GL_NORMALIZE keeps the normals unit), so a tower
 *           nests TOWER -> BLOCK -> CUBE;
 *   GROUND  a wide flat slab: glScalef and CUBE, in grey.
 *
 * The frame sets the view, calls GROUND, and then, with glListBase(base),
 *   glCallLists(11, GL_UNSIGNED_BYTE, "\1\7\5\2\7\5\3\7\5\4\7")
 * (relative to the base: RED TOWER STEP GREEN TOWER STEP BLUE TOWER STEP
 * GOLD TOWER): four towers left to right, each in the material and at
 * the place the state lists before it left behind. After the frame the
 * program prints the front diffuse colour the lists left current:
 *   "diffuse after the lists: 0.90 0.70 0.20" (GOLD's).
 *
 * Two directional lights and an infinite viewer, so each face of a cube
 * has one colour. glOrtho(-5, 5, -3.75, 3.75, -20, 20), the scene turned
 * 20 degrees about x and -25 about y. 320x240. GUIDE_USE_LIST=1 draws the
 * frame (itself calling these lists) from a display list. Writes the
 * picture to argv[1].
 */
#include "guide.h"

#define WIDTH 320
#define HEIGHT 240

enum { CUBE, RED, GREEN, BLUE, GOLD, STEP, BLOCK, TOWER, GROUND, LISTS };

static GLuint base;

static void cube(void)
{
    /* normal, then the four corners counter-clockwise seen from outside */
    static const GLfloat faces[6][3] = {
        {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
    };
    int f, k;

    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        const GLfloat *n = faces[f];
        /* two axes spanning the face: u across it, v = n x u, so u x v = n */
        GLfloat u[3] = {n[2], n[0], n[1]};
        GLfloat v[3] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
                        n[0] * u[1] - n[1] * u[0]};
        glNormal3fv(n);
        for (k = 0; k < 4; k++) {
            GLfloat a = (k == 1 || k == 2) ? 0.5f : -0.5f;
            GLfloat b = (k >= 2) ? 0.5f : -0.5f;
            glVertex3f(0.5f * n[0] + a * u[0] + b * v[0],
                       0.5f * n[1] + a * u[1] + b * v[1],
                       0.5f * n[2] + a * u[2] + b * v[2]);
        }
    }
    glEnd();
}

static void material_list(GLuint name, GLfloat r, GLfloat g, GLfloat b, GLfloat shine)
{
    const GLfloat ambient[] = {0.3f * r, 0.3f * g, 0.3f * b, 1.0f};
    const GLfloat diffuse[] = {r, g, b, 1.0f};
    const GLfloat specular[] = {0.3f, 0.3f, 0.3f, 1.0f};

    glNewList(name, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shine);
    glEndList();
}

static void make_lists(void)
{
    int level;

    base = glGenLists(LISTS);
    glNewList(base + CUBE, GL_COMPILE);
    cube();
    glEndList();

    material_list(base + RED, 0.85f, 0.15f, 0.1f, 10.0f);
    material_list(base + GREEN, 0.2f, 0.75f, 0.25f, 10.0f);
    material_list(base + BLUE, 0.15f, 0.3f, 0.9f, 10.0f);
    material_list(base + GOLD, 0.9f, 0.7f, 0.2f, 60.0f);

    glNewList(base + STEP, GL_COMPILE);
    glTranslatef(2.5f, 0.0f, 0.0f);
    glEndList();

    glNewList(base + BLOCK, GL_COMPILE);
    glPushMatrix();
    glTranslatef(0.0f, 0.5f, 0.0f);
    glCallList(base + CUBE);
    glPopMatrix();
    glEndList();

    glNewList(base + TOWER, GL_COMPILE);
    glPushMatrix();
    for (level = 0; level < 3; level++) {
        glCallList(base + BLOCK);
        glTranslatef(0.0f, 1.0f, 0.0f);
        glScalef(0.7f, 0.7f, 0.7f);
    }
    glPopMatrix();
    glEndList();

    glNewList(base + GROUND, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT, (const GLfloat[]){0.2f, 0.2f, 0.2f, 1.0f});
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (const GLfloat[]){0.55f, 0.55f, 0.55f, 1.0f});
    glMaterialfv(GL_FRONT, GL_SPECULAR, (const GLfloat[]){0.0f, 0.0f, 0.0f, 1.0f});
    glPushMatrix();
    glTranslatef(0.0f, -0.1f, 0.0f);
    glScalef(11.0f, 0.2f, 4.0f);
    glCallList(base + CUBE);
    glPopMatrix();
    glEndList();
}

static void draw(void)
{
    static const GLubyte towers[] = {RED, TOWER, STEP, GREEN, TOWER, STEP,
                                     BLUE, TOWER, STEP, GOLD, TOWER};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, -1.5f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    glCallList(base + GROUND);
    glTranslatef(-3.75f, 0.0f, 0.0f);
    glListBase(base);
    glCallLists((GLsizei)sizeof towers, GL_UNSIGNED_BYTE, towers);
}

int main(int argc, char **argv)
{
    Scene scene;
    const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat dim[] = {0.35f, 0.35f, 0.4f, 1.0f};
    const GLfloat key[] = {-0.5f, 1.0f, 0.8f, 0.0f};
    const GLfloat fill[] = {1.0f, 0.3f, 0.2f, 0.0f};
    GLfloat diffuse[4];

    if (!scene_open(&scene, argc, argv, WIDTH, HEIGHT))
        return 1;

    glClearColor(0.9f, 0.9f, 0.85f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.0, 5.0, -3.75, 3.75, -20.0, 20.0);
    glMatrixMode(GL_MODELVIEW);

    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);

    make_lists();
    guide_frame(draw);

    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    printf("diffuse after the lists: %.2f %.2f %.2f\n", (double)diffuse[0],
           (double)diffuse[1], (double)diffuse[2]);
    return scene_close(&scene);
}
