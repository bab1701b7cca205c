//! Triangles that share their vertices (an indexed mesh, a strip) map and
//! pack each vertex once per batch (`vertex/primitive.rs`,
//! `SharedVertices`). These tests draw the same triangles, in the same
//! order and with the same corners, once sharing and once as independent
//! triangles from plain arrays (which share nothing), and compare the
//! frames byte for byte: lit with two-sided lighting, so that front and
//! back faces pack different colours from one vertex; over several
//! batches; with indices far enough apart to meet in the cache; and with
//! polygon offset, whose z is each polygon's own.

mod common;

use common::{uniform_from, Offscreen};
use softgl::*;

const SIZE: i32 = 192;
/// Grid vertices a side: 6,400 vertices (more than the cache holds) and
/// 12,482 triangles (several batches).
const GRID: usize = 80;

/// A wavy grid over the view with normals and a colour per vertex, and its
/// triangles as index triples, shuffled so that consecutive triangles lie
/// far apart in the store.
struct Mesh {
    xyz: Vec<[f32; 3]>,
    normal: Vec<[f32; 3]>,
    rgba: Vec<[f32; 4]>,
    triangles: Vec<[u32; 3]>,
}

fn mesh(seed: u64) -> Mesh {
    let mut r = uniform_from(seed);
    let (mut xyz, mut normal, mut rgba) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..GRID {
        for i in 0..GRID {
            let (x, y) = (i as f32 / (GRID - 1) as f32 * 2.0 - 1.0, j as f32 / (GRID - 1) as f32 * 2.0 - 1.0);
            // Folds steep enough that some triangles turn their backs.
            let z = 0.35 * (5.0 * x).sin() * (4.0 * y).cos() + 0.05 * r();
            xyz.push([x, y, z]);
            let n = [r() - 0.5, r() - 0.5, 1.0];
            normal.push(n);
            rgba.push([r(), r(), r(), 0.5 + 0.5 * r()]);
        }
    }
    let mut triangles = Vec::new();
    for j in 0..GRID - 1 {
        for i in 0..GRID - 1 {
            let v = |a: usize, b: usize| ((j + b) * GRID + i + a) as u32;
            triangles.push([v(0, 0), v(1, 0), v(1, 1)]);
            triangles.push([v(0, 0), v(1, 1), v(0, 1)]);
        }
    }
    // A fixed shuffle (Fisher–Yates on the same generator).
    for k in (1..triangles.len()).rev() {
        let m = ((r() * (k + 1) as f32) as usize).min(k);
        triangles.swap(k, m);
    }
    Mesh { xyz, normal, rgba, triangles }
}

/// The scene's state: perspective, depth test, two-sided lighting with
/// colour material, and polygon offset if asked.
fn set_up(offset: bool) -> Offscreen {
    let off = Offscreen::new(SIZE, SIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -2.2);
    glRotatef(-68.0, 1.0, 0.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    let pos = [0.5f32, 0.8, 1.0, 0.0];
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr()) };
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    if offset {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.5, 2.0);
    }
    glClearColor(0.1, 0.1, 0.2, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    off
}

/// Points the arrays at `xyz`, `normal` and `rgba` and draws `count`
/// vertices as `mode`, from `indices` if given.
fn draw(mode: GLenum, xyz: &[[f32; 3]], normal: &[[f32; 3]], rgba: &[[f32; 4]], indices: Option<&[u32]>) {
    unsafe {
        glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
        glNormalPointer(GL_FLOAT, 0, normal.as_ptr().cast());
        glColorPointer(4, GL_FLOAT, 0, rgba.as_ptr().cast());
        match indices {
            Some(ix) => glDrawElements(mode, ix.len() as GLsizei, GL_UNSIGNED_INT, ix.as_ptr().cast()),
            None => glDrawArrays(mode, 0, xyz.len() as GLsizei),
        }
    }
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// The frame of `mesh`'s triangles drawn indexed (sharing vertices) and
/// drawn from arrays with every corner copied (sharing none).
fn indexed_and_unshared(m: &Mesh, offset: bool) -> (Vec<u8>, Vec<u8>) {
    let shared = {
        let off = set_up(offset);
        let ix: Vec<u32> = m.triangles.iter().flatten().copied().collect();
        draw(GL_TRIANGLES, &m.xyz, &m.normal, &m.rgba, Some(&ix));
        off.buf.clone()
    };
    let unshared = {
        let off = set_up(offset);
        let corners: Vec<usize> = m.triangles.iter().flatten().map(|&i| i as usize).collect();
        let xyz: Vec<[f32; 3]> = corners.iter().map(|&i| m.xyz[i]).collect();
        let normal: Vec<[f32; 3]> = corners.iter().map(|&i| m.normal[i]).collect();
        let rgba: Vec<[f32; 4]> = corners.iter().map(|&i| m.rgba[i]).collect();
        draw(GL_TRIANGLES, &xyz, &normal, &rgba, None);
        off.buf.clone()
    };
    (shared, unshared)
}

fn assert_same_frames(a: &[u8], b: &[u8], what: &str) {
    let differ = a.chunks_exact(4).zip(b.chunks_exact(4)).filter(|(x, y)| x != y).count();
    assert_eq!(differ, 0, "{what}: {differ} pixels differ");
    // The scene draws something (not a frame of clear colour alone).
    let cleared = set_up(false).buf.clone();
    let covered = a.chunks_exact(4).zip(cleared.chunks_exact(4)).filter(|(x, c)| x != c).count();
    assert!(covered > (SIZE * SIZE / 4) as usize, "{what}: the mesh covers {covered} pixels");
}

#[test]
fn an_indexed_two_sided_lit_mesh_draws_as_its_triangles_drawn_unshared() {
    let m = mesh(7);
    let (shared, unshared) = indexed_and_unshared(&m, false);
    assert_same_frames(&shared, &unshared, "indexed mesh");
}

#[test]
fn an_indexed_mesh_with_polygon_offset_draws_as_its_triangles_drawn_unshared() {
    let m = mesh(11);
    let (shared, unshared) = indexed_and_unshared(&m, true);
    assert_same_frames(&shared, &unshared, "indexed mesh with polygon offset");
}

#[test]
fn a_triangle_strip_draws_as_its_triangles_drawn_unshared() {
    // One long strip zigzagging over the grid's rows, then the same
    // triangles, each with the corners in the order the strip gives them.
    let m = mesh(3);
    let mut strip = Vec::new();
    for j in 0..GRID - 1 {
        for i in 0..GRID {
            let i = if j % 2 == 0 { i } else { GRID - 1 - i };
            strip.push((j * GRID + i) as u32);
            strip.push(((j + 1) * GRID + i) as u32);
        }
    }
    let pick = |ix: &[u32]| -> (Vec<[f32; 3]>, Vec<[f32; 3]>, Vec<[f32; 4]>) {
        (ix.iter().map(|&i| m.xyz[i as usize]).collect(), ix.iter().map(|&i| m.normal[i as usize]).collect(), ix.iter().map(|&i| m.rgba[i as usize]).collect())
    };
    let shared = {
        let off = set_up(false);
        let (xyz, normal, rgba) = pick(&strip);
        draw(GL_TRIANGLE_STRIP, &xyz, &normal, &rgba, None);
        off.buf.clone()
    };
    let unshared = {
        let off = set_up(false);
        let mut corners = Vec::new();
        for i in 2..strip.len() {
            let v = if i % 2 == 0 { [i - 2, i - 1, i] } else { [i - 1, i - 2, i] };
            corners.extend(v.map(|k| strip[k]));
        }
        let (xyz, normal, rgba) = pick(&corners);
        draw(GL_TRIANGLES, &xyz, &normal, &rgba, None);
        off.buf.clone()
    };
    assert_same_frames(&shared, &unshared, "strip");
}
