/* Bitmap text in the style of the OpenGL Programming Guide's font
 * example: a small font of 8x8 glyphs (the rows below, top row first,
 * '#' a set bit) becomes one display list per character, holding
 * glBitmap(8, 8, 0, 0, 10, 0, bits), named base + the character's code.
 * A string is then drawn as the Guide does it:
 *   glListBase(base);
 *   glCallLists(strlen(s), GL_UNSIGNED_BYTE, s);
 * each glBitmap advancing the raster position 10 pixels. Two lines, each
 * with its own colour set before its glRasterPos2i:
 *   "SOFTGL" at (8, 28) in (1.0, 0.8, 0.2),
 *   "BITMAP FONT" at (8, 8) in (0.4, 0.6, 1.0),
 * on a clear colour of (0, 0, 0.2). 128x48, glOrtho(0, 128, 0, 48, -1, 1).
 * GUIDE_USE_LIST=1 draws the frame from a display list (which calls the
 * glyph lists). Writes the picture to argv[1].
 */
#include "guide.h"

#define WIDTH 128
#define HEIGHT 48
#define ADVANCE 10.0f

static const struct {
    char c;
    const char *rows[8];
} font[] = {
    {' ', {"........", "........", "........", "........",
           "........", "........", "........", "........"}},
    {'A', {"..###...", ".#...#..", "#.....#.", "#######.",
           "#.....#.", "#.....#.", "#.....#.", "........"}},
    {'B', {"######..", "#.....#.", "#.....#.", "######..",
           "#.....#.", "#.....#.", "######..", "........"}},
    {'F', {"#######.", "#.......", "#.......", "#####...",
           "#.......", "#.......", "#.......", "........"}},
    {'G', {".#####..", "#.....#.", "#.......", "#..####.",
           "#.....#.", "#.....#.", ".#####..", "........"}},
    {'I', {".#####..", "...#....", "...#....", "...#....",
           "...#....", "...#....", ".#####..", "........"}},
    {'L', {"#.......", "#.......", "#.......", "#.......",
           "#.......", "#.......", "#######.", "........"}},
    {'M', {"#.....#.", "##...##.", "#.#.#.#.", "#..#..#.",
           "#.....#.", "#.....#.", "#.....#.", "........"}},
    {'N', {"#.....#.", "##....#.", "#.#...#.", "#..#..#.",
           "#...#.#.", "#....##.", "#.....#.", "........"}},
    {'O', {".#####..", "#.....#.", "#.....#.", "#.....#.",
           "#.....#.", "#.....#.", ".#####..", "........"}},
    {'P', {"######..", "#.....#.", "#.....#.", "######..",
           "#.......", "#.......", "#.......", "........"}},
    {'S', {".#####..", "#.....#.", "#.......", ".#####..",
           "......#.", "#.....#.", ".#####..", "........"}},
    {'T', {"#######.", "...#....", "...#....", "...#....",
           "...#....", "...#....", "...#....", "........"}},
};

static GLuint base;

static void make_font(void)
{
    size_t g;
    int row, col;

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    base = glGenLists(128);
    for (g = 0; g < sizeof font / sizeof font[0]; g++) {
        GLubyte bits[8];
        /* glBitmap takes the bottom row first */
        for (row = 0; row < 8; row++) {
            const char *pattern = font[g].rows[7 - row];
            bits[row] = 0;
            for (col = 0; col < 8; col++) {
                if (pattern[col] == '#')
                    bits[row] |= (GLubyte)(0x80 >> col);
            }
        }
        glNewList(base + (GLuint)(unsigned char)font[g].c, GL_COMPILE);
        glBitmap(8, 8, 0.0f, 0.0f, ADVANCE, 0.0f, bits);
        glEndList();
    }
}

static void print_string(const char *s)
{
    glListBase(base);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, (const GLubyte *)s);
}

static void draw(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.8f, 0.2f);
    glRasterPos2i(8, 28);
    print_string("SOFTGL");
    glColor3f(0.4f, 0.6f, 1.0f);
    glRasterPos2i(8, 8);
    print_string("BITMAP FONT");
}

int main(int argc, char **argv)
{
    Scene scene;

    if (!scene_open(&scene, argc, argv, WIDTH, HEIGHT))
        return 1;

    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    make_font();
    guide_frame(draw);
    return scene_close(&scene);
}
