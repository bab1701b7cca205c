/* Picking in the style of the OpenGL Programming Guide's selection
 * examples: three overlapping squares at different depths, each with its
 * own name (glLoadName), are drawn once to the picture and then again in
 * GL_SELECT mode through a pick matrix (what gluPickMatrix builds: a 5x5
 * pixel region around a point) at two points. The hit records are printed
 * as the Guide's processHits does:
 *
 *   pick x y: hits = N
 *    number of names for hit = 1
 *     z1 is 0.25; z2 is 0.25
 *     the name is 2
 *
 * 128x128, glOrtho(0, 128, 0, 128, -1, 1). GUIDE_USE_LIST=1 draws the
 * render pass from a display list (selection always runs directly).
 * Writes the picture to argv[1].
 */
#include "guide.h"

#define SIZE 128
#define BUFSIZE 64

static void squares(GLenum mode)
{
    static const GLfloat sq[3][4] = {
        /* x0, y0, size, z */
        {16.0f, 16.0f, 64.0f, 0.5f},
        {48.0f, 48.0f, 64.0f, -0.25f},
        {80.0f, 24.0f, 32.0f, 0.0f},
    };
    static const GLfloat colour[3][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.3f}, {0.2f, 0.3f, 0.9f}};
    int i;

    for (i = 0; i < 3; i++) {
        if (mode == GL_SELECT)
            glLoadName((GLuint)(i + 1));
        glColor3fv(colour[i]);
        glBegin(GL_QUADS);
        glVertex3f(sq[i][0], sq[i][1], sq[i][3]);
        glVertex3f(sq[i][0] + sq[i][2], sq[i][1], sq[i][3]);
        glVertex3f(sq[i][0] + sq[i][2], sq[i][1] + sq[i][2], sq[i][3]);
        glVertex3f(sq[i][0], sq[i][1] + sq[i][2], sq[i][3]);
        glEnd();
    }
}

static void process_hits(GLint hits, const GLuint *buffer)
{
    const GLuint *ptr = buffer;
    GLint i;
    GLuint j, names;

    printf("hits = %d\n", hits);
    for (i = 0; i < hits; i++) {
        names = *ptr++;
        printf(" number of names for hit = %u\n", names);
        printf("  z1 is %g;", (double)*ptr++ / 0xffffffff);
        printf(" z2 is %g\n", (double)*ptr++ / 0xffffffff);
        for (j = 0; j < names; j++)
            printf("  the name is %u\n", *ptr++);
    }
}

static void pick(int x, int y)
{
    GLuint buffer[BUFSIZE];
    GLint viewport[4];
    GLint hits;

    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(BUFSIZE, buffer);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);

    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    /* gluPickMatrix(x, y, 5, 5, viewport) */
    glTranslatef((viewport[2] - 2.0f * (x - viewport[0])) / 5.0f,
                 (viewport[3] - 2.0f * (y - viewport[1])) / 5.0f, 0.0f);
    glScalef(viewport[2] / 5.0f, viewport[3] / 5.0f, 1.0f);
    glOrtho(0.0, SIZE, 0.0, SIZE, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    squares(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    hits = glRenderMode(GL_RENDER);
    printf("pick %d %d: ", x, y);
    process_hits(hits, buffer);
}

static void draw(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    squares(GL_RENDER);
}

int main(int argc, char **argv)
{
    Scene scene;

    if (!scene_open(&scene, argc, argv, SIZE, SIZE))
        return 1;

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SIZE, 0.0, SIZE, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    guide_frame(draw);

    pick(60, 60);   /* inside squares 1 and 2 */
    pick(90, 30);   /* inside square 3 only */
    pick(4, 120);   /* nothing */

    return scene_close(&scene);
}
