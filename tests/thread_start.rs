//! When the library starts threads: a frame of small work (a clear and
//! draws below the sharing threshold) starts none, and a large clear starts
//! the crew once, which the next large clear reuses. (This file is a
//! process of its own with one test, so the thread count it reads from
//! /proc is the test's and the library's alone, and `SOFTGL_THREADS=2`
//! set at its start holds for every draw in it.)

mod common;
use common::*;
use softgl::*;

/// Threads of this process (Linux), from /proc.
fn threads() -> Option<usize> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status.lines().find_map(|l| l.strip_prefix("Threads:")).and_then(|v| v.trim().parse().ok())
}

#[test]
fn small_work_starts_no_thread_and_a_large_clear_starts_the_crew_once() {
    std::env::set_var("SOFTGL_THREADS", "2");
    let Some(before) = threads() else { return };
    {
        // The benchmark's one-frame process: 768 × 256, a clear, and quads
        // of 128 × 128 depth-tested and blended.
        let ctx = Offscreen::new(768, 256);
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glEnable(GL_DEPTH_TEST);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        ctx.pixel_projection();
        for k in 0..3 {
            let x = 256.0 * k as f32;
            glColor4f(1.0, 0.0, 0.0, 0.5);
            quad(x + 32.0, 32.0, x + 160.0, 160.0, -0.5);
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glColor4f(0.0, 1.0, 0.0, 0.5);
            quad(x + 96.0, 96.0, x + 224.0, 224.0, 0.5);
            glDisable(GL_BLEND);
        }
        glFinish();
        assert_eq!(ctx.pixel(100, 100), [127, 128, 0, 128]);
        assert_eq!(threads(), Some(before), "a thread was started for small work");
    }
    // A 2048² clear is shared: the crew (one thread beside this one) starts,
    // and stays for the next.
    let ctx = Offscreen::new(2048, 2048);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    assert_eq!(threads(), Some(before + 1));
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(threads(), Some(before + 1));
    assert_eq!((ctx.pixel(0, 0), ctx.pixel(2047, 2047)), ([255, 0, 0, 255], [255, 0, 0, 255]));
}
