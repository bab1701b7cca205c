//! Draws of many batches on two threads, where the calling thread draws one
//! band of rows and the rasterizing thread the other, with a cut that moves
//! from draw to draw by the times measured: the bytes must be those of the
//! same primitives drawn one batch at a time on the calling thread alone.
//! (This file is a process of its own, so `SOFTGL_THREADS=2` set at its
//! start holds for every draw in it.)

mod common;
use common::*;
use softgl::*;

/// Small triangles (about 10–40 pixels) with their corners' rows in
/// `rows`: positions (x, y, z) and RGBA colours, from a fixed seed.
fn triangles(seed: u64, n: usize, width: f32, rows: (f32, f32)) -> (Vec<f32>, Vec<u8>) {
    let mut next = uniform_from(seed);
    let (mut xyz, mut rgba) = (Vec::new(), Vec::new());
    for _ in 0..n {
        let (cx, cy) = (next() * width, rows.0 + next() * (rows.1 - rows.0));
        for _ in 0..3 {
            xyz.extend([cx + (next() - 0.5) * 9.0, (cy + (next() - 0.5) * 9.0).clamp(rows.0, rows.1), next() * 2.0 - 1.0]);
            rgba.extend([0, 1, 2, 3].map(|_| (next() * 255.0) as u8));
        }
    }
    (xyz, rgba)
}

/// Clears, then draws the triangles `per_draw` at a time, depth-tested and
/// blended (so both the order of fragments and which ones pass matter);
/// the colour buffer's bytes.
fn draw(off: &Offscreen, xyz: &[f32], rgba: &[u8], per_draw: usize) -> Vec<u8> {
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba.as_ptr().cast());
    let vertices = xyz.len() / 3;
    let mut first = 0;
    while first < vertices {
        let count = (per_draw * 3).min(vertices - first);
        glDrawArrays(GL_TRIANGLES, first as GLint, count as GLsizei);
        first += count;
    }
    glFinish();
    off.buf.clone()
}

#[test]
fn shared_band_draws_give_the_bytes_of_single_batch_draws_wherever_the_rows_are_cut() {
    let off = two_thread_blended_arrays(256, 256);
    // Everywhere, then only near the bottom and only near the top, so that
    // the measured times pull the cut one way and then the other.
    let scenes = [(1, (0.0, 256.0)), (2, (0.0, 40.0)), (3, (200.0, 256.0)), (4, (0.0, 256.0))];
    for (seed, rows) in scenes {
        let (xyz, rgba) = triangles(seed, 8000, 256.0, rows);
        // Under 1,024 small triangles a draw is one batch, drawn where it
        // fills, without the rasterizing thread.
        let expected = draw(&off, &xyz, &rgba, 500);
        for round in 0..4 {
            let got = draw(&off, &xyz, &rgba, 8000);
            let differing = got.chunks(4).zip(expected.chunks(4)).filter(|(a, b)| a != b).count();
            assert_eq!(differing, 0, "scene {seed}, draw {round}: {differing} pixels differ from single-batch draws");
        }
    }
}
