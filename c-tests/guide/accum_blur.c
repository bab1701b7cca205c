/* The accumulation buffer in the style of the OpenGL Programming Guide's
 * accum examples, three panels of 160x120:
 *
 *  1. scene antialiasing: a thin rotated triangle fan drawn eight times with
 *     sub-pixel jitter of the projection, each pass added with
 *     glAccum(GL_ACCUM, 1/8), then glAccum(GL_RETURN, 1);
 *  2. motion blur: a square drawn at six positions with weights falling off
 *     (GL_LOAD for the first, GL_MULT to fade what is there, GL_ACCUM for
 *     each new one), returned with GL_RETURN 1;
 *  3. GL_ADD and a scissored GL_RETURN: the panel-2 image brightened by
 *     glAccum(GL_ADD, 0.1) and returned at 0.8 inside a scissor box only,
 *     with the colour mask keeping red.
 *
 * Every accumulated value stays within [-1, 1], the range in which the spec
 * defines the operations (the colours and alphas are chosen so that 0.1
 * added to any of them stays at most 1).
 *
 * glOrtho(0, 160, 0, 120, -1, 1). Each panel is one guide_frame(), so
 * with GUIDE_USE_LIST=1 the accumulation commands run from display lists.
 * Writes the strip to argv[1].
 */
#include "guide.h"

#define W 160
#define H 120

static const GLfloat jitter[8][2] = {
    {-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f}, {-0.414498f, -0.192829f},
    {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f}, {0.102254f, 0.299133f}, {0.164216f, -0.054399f},
};

static void ortho(GLfloat dx, GLfloat dy)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* A jitter of (dx, dy) pixels moves the scene by that much. */
    glOrtho(-dx, W - dx, -dy, H - dy, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void fan(void)
{
    int i;
    glColor3f(1.0f, 0.85f, 0.3f);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 9; i++) {
        GLfloat a0 = 0.6981317f * (GLfloat)i, a1 = a0 + 0.12f;
        glVertex2f(80.0f, 60.0f);
        glVertex2f(80.0f + 55.0f * cosf(a0), 60.0f + 55.0f * sinf(a0));
        glVertex2f(80.0f + 55.0f * cosf(a1), 60.0f + 55.0f * sinf(a1));
    }
    glEnd();
}

static void square_at(GLfloat x)
{
    glColor4f(0.3f, 0.8f, 0.85f, 0.7f);
    glRectf(x, 40.0f, x + 30.0f, 80.0f);
}

static void blur(void)
{
    int k;
    for (k = 0; k < 6; k++) {
        glClear(GL_COLOR_BUFFER_BIT);
        square_at(20.0f + 16.0f * (GLfloat)k);
        if (k == 0) {
            glAccum(GL_LOAD, 1.0f);
        } else {
            glAccum(GL_MULT, 0.7f);
            glAccum(GL_ACCUM, 0.3f);
        }
    }
    glAccum(GL_RETURN, 1.0f);
}

/* 1. Antialiasing by jittered accumulation. */
static void antialiased(void)
{
    int k;
    glClear(GL_ACCUM_BUFFER_BIT);
    for (k = 0; k < 8; k++) {
        ortho(jitter[k][0], jitter[k][1]);
        glClear(GL_COLOR_BUFFER_BIT);
        fan();
        glAccum(GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);
}

/* 2. Motion blur. */
static void motion_blur(void)
{
    ortho(0.0f, 0.0f);
    blur();
}

/* 3. ADD, then a scissored, masked RETURN over the panel-2 picture. */
static void brightened(void)
{
    blur();
    glAccum(GL_ADD, 0.1f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(40, 30, 80, 60);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 0.8f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
}

int main(int argc, char **argv)
{
    Scene s;
    if (!scene_open_accum(&s, argc, argv, W, H, 3, 16)) {
        return 1;
    }
    glClearColor(0.1f, 0.1f, 0.15f, 0.6f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    guide_frame(antialiased);
    scene_end_panel(&s);
    guide_frame(motion_blur);
    scene_end_panel(&s);
    guide_frame(brightened);
    return scene_close(&s);
}
