/* fork_after_threads.c: a process that draws on several threads, forks, and
 * draws again in both parent and child.
 *
 * Tools fork after rendering (Python's multiprocessing, a CI driver that
 * renders one picture and then spawns workers). A fork copies only the
 * calling thread, so a child must not hand work to threads it does not
 * have. Run with SOFTGL_THREADS=2 and SOFTGL_THREAD_MIN_PIXELS=0 so that
 * every batch is shared between threads. The parent draws a frame, forks,
 * and then parent and child each draw the same frame again into their own
 * buffer: both must finish (an alarm ends a child that hangs) and both
 * must give the first frame's bytes. Exit status 0 means both did.
 */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

#define SIZE 256

/* Overlapping blended, depth-tested quads over the whole buffer. */
static void draw_frame(void)
{
    int k;
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (k = 0; k < 6; k++) {
        float o = 0.1f * (float)k;
        glBegin(GL_QUADS);
        glColor4f(1.0f - o, o, 0.5f, 0.6f);
        glVertex3f(-1.0f + o, -1.0f, -o);
        glColor4f(o, 1.0f, 1.0f - o, 0.4f);
        glVertex3f(1.0f, -1.0f + o, o);
        glColor4f(0.5f, o, 1.0f, 0.8f);
        glVertex3f(1.0f - o, 1.0f, -o);
        glColor4f(1.0f, 1.0f - o, o, 0.5f);
        glVertex3f(-1.0f, 1.0f - o, o);
        glEnd();
    }
    glFinish();
}

/* A context on `buffer`, one frame drawn into it; 0 on failure. */
static int render(GLubyte *buffer, OSMesaContext *ctx)
{
    *ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!*ctx || !OSMesaMakeCurrent(*ctx, buffer, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
        fprintf(stderr, "no context\n");
        return 0;
    }
    draw_frame();
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "GL error\n");
        return 0;
    }
    return 1;
}

/* Draws a frame in a fresh context and buffer and compares it with
 * `first`; 0 if it differs or fails. */
static int again(const GLubyte *first, const char *who)
{
    GLubyte *buffer = (GLubyte *)calloc(SIZE * SIZE, 4);
    OSMesaContext ctx;
    int same;
    if (!buffer || !render(buffer, &ctx)) {
        fprintf(stderr, "%s: drawing failed\n", who);
        return 0;
    }
    same = memcmp(buffer, first, SIZE * SIZE * 4) == 0;
    if (!same) {
        fprintf(stderr, "%s: the frame differs from the one drawn before the fork\n", who);
    }
    OSMesaDestroyContext(ctx);
    free(buffer);
    return same;
}

int main(void)
{
    GLubyte *first = (GLubyte *)calloc(SIZE * SIZE, 4);
    OSMesaContext ctx;
    pid_t child;
    int status = 0, ok;
    if (!first || !render(first, &ctx)) {
        return 1;
    }
    OSMesaDestroyContext(ctx);
    fflush(NULL);
    child = fork();
    if (child < 0) {
        perror("fork");
        return 1;
    }
    if (child == 0) {
        /* A child that hands its work to threads it lacks never finishes. */
        alarm(30);
        _exit(again(first, "child") ? 0 : 1);
    }
    ok = again(first, "parent");
    if (waitpid(child, &status, 0) != child) {
        perror("waitpid");
        return 1;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "child failed (%s)\n", WIFSIGNALED(status) ? "killed: it hung" : "exit status");
        return 1;
    }
    free(first);
    puts(ok ? "fork_after_threads: parent and child drew the same bytes" : "fork_after_threads: parent differs");
    return ok ? 0 : 1;
}
