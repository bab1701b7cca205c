//! Draws on a framebuffer larger than the cache, which are binned into
//! bands of rows that fit it (each band drawing only the primitives that
//! may reach it, on two threads): the bytes must be those of the same
//! draws cut by the scissor into halves small enough to be drawn unbinned.
//! (This file is a process of its own, so `SOFTGL_THREADS=2` set at its
//! start holds for every draw in it.)

mod common;
use common::*;
use softgl::*;

const WIDTH: i32 = 2048;
/// With 24 depth and 8 stencil bits, 9 bytes a pixel: 18 MiB of rows, above
/// the binning threshold (16 MiB); each half, 9 MiB, below it.
const HEIGHT: i32 = 1024;

/// Triangles of 2 to about 150 pixels across, some reaching past the
/// framebuffer's edges, with positions (x, y, z) and RGBA colours, from a
/// fixed seed.
fn triangles(seed: u64, n: usize) -> (Vec<f32>, Vec<u8>) {
    let mut next = uniform_from(seed);
    let (mut xyz, mut rgba) = (Vec::new(), Vec::new());
    for _ in 0..n {
        let (cx, cy) = (next() * (WIDTH + 100) as f32 - 50.0, next() * (HEIGHT + 100) as f32 - 50.0);
        let size = 2.0 + 150.0 * next() * next();
        for _ in 0..3 {
            xyz.extend([cx + (next() - 0.5) * size, cy + (next() - 0.5) * size, next() * 2.0 - 1.0]);
            rgba.extend([0, 1, 2, 3].map(|_| (next() * 255.0) as u8));
        }
    }
    (xyz, rgba)
}

/// Draws the triangles filled, then some of them again with their front
/// faces as outlines and then as corner points (their back faces filled,
/// so that the binned batches mix lines or points with triangles), in one
/// draw each, depth-tested and blended (so both the order of fragments and
/// which ones pass matter).
fn draw(xyz: &[f32], rgba: &[u8]) {
    glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba.as_ptr().cast());
    let vertices = (xyz.len() / 3) as GLsizei;
    glDrawArrays(GL_TRIANGLES, 0, vertices);
    glLineWidth(3.0);
    glPointSize(5.0);
    for mode in [GL_LINE, GL_POINT] {
        glPolygonMode(GL_FRONT, mode);
        glDrawArrays(GL_TRIANGLES, 0, vertices.min(30_000));
    }
    glPolygonMode(GL_FRONT, GL_FILL);
}

/// The colour buffer's bytes after clearing and drawing, whole or in the
/// scissored halves.
fn picture(off: &Offscreen, xyz: &[f32], rgba: &[u8], halves: bool) -> Vec<u8> {
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if halves {
        glEnable(GL_SCISSOR_TEST);
        for y in [0, HEIGHT / 2] {
            glScissor(0, y, WIDTH, HEIGHT / 2);
            draw(xyz, rgba);
        }
    } else {
        draw(xyz, rgba);
    }
    glFinish();
    off.buf.clone()
}

#[test]
fn binned_draws_give_the_bytes_of_unbinned_draws() {
    let off = two_thread_blended_arrays(WIDTH, HEIGHT);
    // More triangles than a binned batch holds (65,536), so that the
    // draw is binned batch by batch.
    let (xyz, rgba) = triangles(7, 70_000);
    let unbinned = picture(&off, &xyz, &rgba, true);
    let background = unbinned.chunks(4).filter(|p| *p == [26, 51, 77, 255]).count();
    assert!(background < unbinned.len() / 4 / 2, "the triangles cover most of the picture ({background} background pixels)");
    for round in 0..2 {
        let binned = picture(&off, &xyz, &rgba, false);
        let differing = binned.chunks(4).zip(unbinned.chunks(4)).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0, "draw {round}: {differing} pixels differ from the unbinned draws");
    }
}
