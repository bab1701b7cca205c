//! Several application threads, each with a context of its own, drawing at
//! once while every batch is shared between threads: their draws hand
//! bands to the one crew of threads the process keeps (a draw made while
//! another holds it draws alone), and each must finish with the bytes the
//! same frame has when drawn alone. (This file is a process of its own, so
//! the thread settings made at its start hold for every draw in it.)

mod common;
use common::*;
use softgl::*;

const SIZE: i32 = 256;

/// Overlapping blended, depth-tested quads over the whole buffer, a few
/// draws of one batch each; the colour buffer's bytes.
fn frame(off: &Offscreen, shade: f32) -> Vec<u8> {
    glClearColor(0.1, 0.2, shade, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for k in 0..6 {
        let o = 0.1 * k as f32;
        glBegin(GL_QUADS);
        glColor4f(1.0 - o, o, shade, 0.6);
        glVertex3f(-1.0 + o, -1.0, -o);
        glColor4f(o, 1.0, 1.0 - o, 0.4);
        glVertex3f(1.0, -1.0 + o, o);
        glColor4f(shade, o, 1.0, 0.8);
        glVertex3f(1.0 - o, 1.0, -o);
        glColor4f(1.0, 1.0 - o, o, 0.5);
        glVertex3f(-1.0, 1.0 - o, o);
        glEnd();
    }
    glFinish();
    off.buf.clone()
}

#[test]
fn contexts_drawing_at_once_on_several_threads_share_the_crew_and_keep_their_bytes() {
    std::env::set_var("SOFTGL_THREADS", "2");
    std::env::set_var("SOFTGL_THREAD_MIN_PIXELS", "0");
    let shades = [0.0f32, 0.3, 0.6, 0.9];
    // Each frame drawn alone first, on this thread.
    let alone: Vec<Vec<u8>> = shades
        .iter()
        .map(|&shade| {
            let off = Offscreen::new(SIZE, SIZE);
            frame(&off, shade)
        })
        .collect();
    let workers: Vec<_> = shades
        .iter()
        .map(|&shade| {
            std::thread::spawn(move || {
                let off = Offscreen::new(SIZE, SIZE);
                (0..20).map(|_| frame(&off, shade)).collect::<Vec<_>>()
            })
        })
        .collect();
    // The draws above shared their batches, so the crew's thread runs.
    let names: Vec<String> = std::fs::read_dir("/proc/self/task")
        .map(|tasks| tasks.flatten().filter_map(|t| std::fs::read_to_string(t.path().join("comm")).ok()).collect())
        .unwrap_or_default();
    assert!(names.iter().any(|n| n.starts_with("softgl-")), "no crew thread among {names:?}");
    for ((worker, expected), shade) in workers.into_iter().zip(&alone).zip(shades) {
        let frames = worker.join().expect("a drawing thread panicked");
        for (k, got) in frames.iter().enumerate() {
            assert!(got == expected, "shade {shade}: frame {k} drawn beside the other threads differs from the frame drawn alone");
        }
    }
}
