/* bench.h: the frame loop of softgl's benchmark scenes (softgl-bench).
 *
 * Include this first: it asks for POSIX clock_gettime before any system
 * header is read. A scene file then defines three functions and nothing
 * else; this header supplies main():
 *
 *   static int  scene_init(Bench *b);   state and data, once; 0 = failure
 *   static void scene_frame(Bench *b);  one frame, exactly the same pixels
 *                                       every time it is called
 *   static void scene_free(Bench *b);   releases what scene_init made
 *
 * and, when it has a size knob (a triangle count), defines
 * BENCH_PARAM_DEFAULT before including this header. scene_init reports the
 * work of one frame with bench_work():
 * fragments drawn ("pixels"), triangles submitted ("triangles"), and the
 * least number of bytes a frame must write to the colour and depth buffers
 * ("bytes_written"), for the bandwidth comparison.
 *
 * Usage: scene OUT.pam|- WIDTH HEIGHT FRAMES WARMUP [PARAM]
 *
 * The program creates an OSMesa context (OSMESA_RGBA, 8-bit channels,
 * 24 depth bits, no stencil) on a malloc'd buffer, prints
 * "renderer: <GL_RENDERER>" and "version: <GL_VERSION>", renders WARMUP
 * frames, then times FRAMES frames one by one with CLOCK_MONOTONIC
 * around [scene_frame + glFinish] and prints "frame_ms <milliseconds>" for
 * each (after the last, so printing is not timed). It then checks
 * glGetError(), reads the last frame back with glReadPixels (which must
 * agree with the OSMesa buffer) and writes it as a binary PAM (P7,
 * RGB_ALPHA, rows top to bottom) unless OUT is "-". Last it prints
 * "peak_rss_kib <KiB>", the process's peak resident memory (VmHWM; -1 where
 * the system does not tell). Exit status 0 means
 * every step held; anything else is explained on stderr.
 *
 * With BENCH_PERSPECTIVE_HINT=fastest (or nicest) in the environment, the
 * program calls glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST) (or
 * GL_NICEST) before scene_init: the quality setting GL itself offers.
 */
#ifndef BENCH_H
#define BENCH_H

#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

typedef struct Bench {
    int width;
    int height;
    long param;   /* the scene's size knob; BENCH_PARAM_DEFAULT unless given */
    void *data;   /* the scene's own */
} Bench;

static int scene_init(Bench *b);
static void scene_frame(Bench *b);
static void scene_free(Bench *b);

#ifndef BENCH_PARAM_DEFAULT
#define BENCH_PARAM_DEFAULT 0
#endif

/* One line of the frame's work: "<what> <amount>". */
static inline void bench_work(const char *what, double amount)
{
    printf("%s %.0f\n", what, amount);
}

/* The scene's random numbers: a fixed-seed LCG, the same on every
 * implementation and every run. */
static unsigned int bench_lcg_state = 12345u;

static inline float bench_random(void)
{
    bench_lcg_state = bench_lcg_state * 1664525u + 1013904223u;
    return (float)(bench_lcg_state >> 8) / 16777216.0f; /* [0, 1) */
}

/* The fixed 1024 x 1024 world of the scenes of small shapes, mapped onto
 * the viewport by glOrtho(0,1024,0,1024,-1,1) (so a bigger viewport renders
 * the same picture with more pixels), with depth test GL_LESS, smooth
 * shading, and the clear colour and depth their frames clear to. */
static inline void bench_small_shapes_world(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1024.0, 0.0, 1024.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClearDepth(1.0);
}

static inline double bench_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static inline int bench_write_pam(const char *path, const GLubyte *rows_bottom_up,
                                  int width, int height)
{
    size_t row = (size_t)width * 4;
    FILE *f = fopen(path, "wb");
    int y;
    if (!f) {
        fprintf(stderr, "cannot open %s\n", path);
        return 0;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
            width, height);
    for (y = height - 1; y >= 0; y--) {
        if (fwrite(rows_bottom_up + (size_t)y * row, 1, row, f) != row) {
            fclose(f);
            fprintf(stderr, "short write to %s\n", path);
            return 0;
        }
    }
    return fclose(f) == 0;
}

/* The process's peak resident memory so far (VmHWM), in KiB, or -1 where
 * /proc/self/status does not say. Read by the program itself because a
 * child's ru_maxrss on Linux starts from its parent's high-water mark. */
static inline long bench_peak_rss_kib(void)
{
    char line[256];
    long kib = -1;
    FILE *f = fopen("/proc/self/status", "r");
    if (!f) {
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "VmHWM:", 6) == 0) {
            kib = atol(line + 6);
            break;
        }
    }
    fclose(f);
    return kib;
}

int main(int argc, char **argv)
{
    Bench b;
    OSMesaContext ctx;
    GLubyte *pixels, *readback;
    double *times;
    size_t size;
    int frames, warmup, i, status = 0;
    GLenum err;
    const char *hint;

    if (argc < 6) {
        fprintf(stderr, "usage: %s OUT.pam|- WIDTH HEIGHT FRAMES WARMUP [PARAM]\n",
                argc > 0 ? argv[0] : "scene");
        return 2;
    }
    memset(&b, 0, sizeof b);
    b.width = atoi(argv[2]);
    b.height = atoi(argv[3]);
    frames = atoi(argv[4]);
    warmup = atoi(argv[5]);
    b.param = argc > 6 ? atol(argv[6]) : BENCH_PARAM_DEFAULT;
    if (b.width <= 0 || b.height <= 0 || frames < 0 || warmup < 0) {
        fprintf(stderr, "bad size or frame count\n");
        return 2;
    }
    size = (size_t)b.width * (size_t)b.height * 4;
    pixels = (GLubyte *)malloc(size);
    readback = (GLubyte *)malloc(size);
    times = (double *)malloc(sizeof(double) * (size_t)(frames + 1));
    if (!pixels || !readback || !times) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, b.width, b.height)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    printf("renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    printf("version: %s\n", (const char *)glGetString(GL_VERSION));
    glViewport(0, 0, b.width, b.height);
    hint = getenv("BENCH_PERSPECTIVE_HINT");
    if (hint && strcmp(hint, "fastest") == 0) {
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
    } else if (hint && strcmp(hint, "nicest") == 0) {
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    }
    if (!scene_init(&b)) {
        fprintf(stderr, "scene_init failed\n");
        return 1;
    }

    for (i = 0; i < warmup; i++) {
        scene_frame(&b);
        glFinish();
    }
    for (i = 0; i < frames; i++) {
        double t0 = bench_now_ms();
        scene_frame(&b);
        glFinish();
        times[i] = bench_now_ms() - t0;
    }
    for (i = 0; i < frames; i++) {
        printf("frame_ms %.4f\n", times[i]);
    }

    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "glGetError() = 0x%04x\n", (unsigned)err);
        status = 1;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, b.width, b.height, GL_RGBA, GL_UNSIGNED_BYTE, readback);
    if (frames + warmup > 0 && memcmp(readback, pixels, size) != 0) {
        fprintf(stderr, "glReadPixels disagrees with the OSMesa buffer\n");
        status = 1;
    }
    if (strcmp(argv[1], "-") != 0 && !bench_write_pam(argv[1], readback, b.width, b.height)) {
        status = 1;
    }
    scene_free(&b);
    OSMesaDestroyContext(ctx);
    free(times);
    free(readback);
    free(pixels);
    printf("peak_rss_kib %ld\n", bench_peak_rss_kib());
    return status;
}

#endif
