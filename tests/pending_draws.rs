//! Small draws of filled polygons wait for the next one and are drawn
//! together (`vertex/pending.rs`). The first test draws one scene three
//! times and compares the frames byte for byte: letting the draws join;
//! with `glFinish` after every draw, which finishes each on its own; and
//! on the generic path (`SOFTGL_GENERIC=1`, in a child process), where no
//! draw waits. The
//! scene mixes every polygon mode, short recorded blocks, array draws,
//! two-sided lighting, matrix, light and material changes and state
//! queries between draws (which keep them waiting, but for a projection
//! under a user clip plane), state changes
//! between draws (which must finish the draws before them), flat shading
//! and line mode (which must not join),
//! and more vertices than one pending draw holds. Also: every way of
//! reading the buffer sees the draws before it, and a destroyed context
//! writes nothing more.

mod common;

use common::{uniform_from, Offscreen};
use softgl::*;

const SIZE: i32 = 96;

/// Called after every draw of [`scene`].
type AfterDraw = fn();

fn nothing() {}

fn finish_each() {
    glFinish();
}

/// A strip of `n` vertices around `(x, y)` with a colour and a normal per
/// vertex, as one `glBegin`/`glEnd` block of `mode`.
fn block(mode: GLenum, n: usize, x: f32, y: f32, r: &mut impl FnMut() -> f32) {
    glBegin(mode);
    for k in 0..n {
        let a = k as f32 * 0.9;
        glColor4f(r(), r(), r(), 0.4 + 0.6 * r());
        glNormal3f(r() - 0.5, r() - 0.5, 1.0);
        glTexCoord2f(r() * 2.0, r() * 2.0);
        glVertex3f(x + 0.25 * a.cos() * (1.0 + 0.3 * r()), y + 0.25 * a.sin() + 0.05 * k as f32, r() - 0.5);
    }
    glEnd();
}

fn scene(after: AfterDraw) -> Vec<u8> {
    let off = Offscreen::new(SIZE, SIZE);
    let mut r = uniform_from(7);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -2.0);
    glRotatef(-25.0, 1.0, 0.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    glEnable(GL_COLOR_MATERIAL);
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let modes = [GL_TRIANGLE_STRIP, GL_QUAD_STRIP, GL_TRIANGLE_FAN, GL_POLYGON, GL_TRIANGLES, GL_QUADS];
    // Every mode, many times: more vertices than a pending draw holds;
    // each block under a matrix of its own, which keeps the draws before
    // it waiting.
    for i in 0..160 {
        let mode = modes[i % modes.len()];
        // Lights and materials of its own too, which keep them waiting
        // as well.
        let f = i as f32 / 160.0;
        let specular = [f, 1.0 - f, 0.5, 1.0];
        let light = [0.6 - f, 0.3 + f, 1.0, 0.0];
        unsafe {
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular.as_ptr());
            glLightfv(GL_LIGHT0, GL_POSITION, light.as_ptr());
        }
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 4.0 + 60.0 * f);
        glColorMaterial(GL_FRONT_AND_BACK, if i % 3 == 0 { GL_DIFFUSE } else { GL_AMBIENT_AND_DIFFUSE });
        if i % 5 == 0 {
            // Queries of state, which keep them waiting.
            let mut v = 0;
            unsafe { glGetIntegerv(GL_MATRIX_MODE, &mut v) };
            assert_eq!((glGetError(), glIsEnabled(GL_LIGHTING), v as GLenum), (GL_NO_ERROR, 1, GL_MODELVIEW));
        }
        glPushMatrix();
        glRotatef(i as f32 * 7.0, 0.2, 0.3, 1.0);
        block(mode, 12 + i % 13, r() * 1.6 - 0.8, r() * 1.6 - 0.8, &mut r);
        glPopMatrix();
        after();
    }
    // Two-sided lighting, which picks a face's colours when it is drawn,
    // off for a few draws in front of the rest: it must finish the draws
    // before it.
    glClear(GL_DEPTH_BUFFER_BIT);
    for two_side in [GL_TRUE, GL_FALSE] {
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side as GLint);
        for i in 0..4 {
            block(modes[i], 14, r() - 0.5, r() - 0.5, &mut r);
            after();
        }
    }
    glFlush();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    // A user clip plane, taken through the projection each draw is drawn
    // under: a change of the projection must finish the draws before it.
    glClear(GL_DEPTH_BUFFER_BIT);
    let plane = [1.0f64, 0.3, 0.0, 0.1];
    unsafe { glClipPlane(GL_CLIP_PLANE0, plane.as_ptr()) };
    glEnable(GL_CLIP_PLANE0);
    for i in 0..6 {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        let k = 0.4 + 0.1 * i as f64;
        glFrustum(-k, k, -k, k, 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        block(GL_TRIANGLE_STRIP, 16, r() - 0.5, r() - 0.5, &mut r);
        after();
    }
    glDisable(GL_CLIP_PLANE0);
    // Between blocks, state changes: each must finish the draws before it.
    let texels: Vec<u8> = (0..16 * 16 * 4).map(|i| (i * 37 % 256) as u8).collect();
    let _tex = common::texture_2d(16, 16, &texels, GL_LINEAR, GL_MODULATE);
    block(GL_TRIANGLE_STRIP, 20, 0.0, 0.0, &mut r);
    after();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    block(GL_QUAD_STRIP, 20, 0.1, -0.2, &mut r);
    after();
    glDisable(GL_LIGHTING);
    block(GL_TRIANGLE_FAN, 10, -0.3, 0.2, &mut r);
    after();
    glDisable(GL_TEXTURE_2D);
    // Flat shading and line mode, whose triangles' provoking vertices and
    // edge flags matter, between smooth filled draws; in front of what
    // came before.
    glClear(GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    for _ in 0..4 {
        block(GL_QUAD_STRIP, 14, r() - 0.5, r() - 0.5, &mut r);
        after();
    }
    glShadeModel(GL_SMOOTH);
    block(GL_TRIANGLE_STRIP, 14, 0.2, 0.3, &mut r);
    after();
    glClear(GL_DEPTH_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for _ in 0..4 {
        block(GL_POLYGON, 9, r() - 0.5, r() - 0.5, &mut r);
        after();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    // Small array draws, by position and indexed.
    let xyz: Vec<f32> = (0..30).map(|_| r() * 1.6 - 0.8).collect();
    let rgba: Vec<f32> = (0..40).map(|_| r()).collect();
    let indices: Vec<u16> = vec![0, 1, 2, 2, 1, 3, 4, 5, 6, 7, 8, 9, 9, 0, 4];
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
    glColorPointer(4, GL_FLOAT, 0, rgba.as_ptr().cast());
    for k in 0..3 {
        glDrawArrays(GL_TRIANGLE_STRIP, k, 7);
        after();
        unsafe { glDrawElements(GL_TRIANGLES, indices.len() as i32, GL_UNSIGNED_SHORT, indices.as_ptr().cast()) };
        after();
    }
    // Few vertices at many positions: more triangles than a pending draw
    // holds, over a few draws.
    let repeated: Vec<u16> = (0..3000).map(|i| [3u16, 5, 8][i % 3]).collect();
    for _ in 0..6 {
        unsafe { glDrawElements(GL_TRIANGLES, repeated.len() as i32, GL_UNSIGNED_SHORT, repeated.as_ptr().cast()) };
        after();
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    // The last draws wait for the read.
    for i in 0..5 {
        block(modes[i], 16, r() - 0.5, r() - 0.5, &mut r);
        after();
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut read = vec![0u8; (SIZE * SIZE * 4) as usize];
    unsafe { glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, read.as_mut_ptr().cast()) };
    assert_eq!(read, off.buf, "glReadPixels disagrees with the buffer");
    read
}

/// Where [`scene_on_the_generic_path`] writes its frame, when set.
const SCENE_OUT: &str = "SOFTGL_TEST_PENDING_SCENE_OUT";

/// Run in a child process by the test below, under `SOFTGL_GENERIC=1`:
/// there no draw joins another, each is drawn when it is issued.
#[test]
#[ignore = "run in a child process by joined_draws_give_the_bytes_of_draws_drawn_one_by_one"]
fn scene_on_the_generic_path() {
    let out = std::env::var_os(SCENE_OUT).expect("run by joined_draws_give_the_bytes_of_draws_drawn_one_by_one");
    std::fs::write(out, scene(nothing)).unwrap();
}

#[test]
fn joined_draws_give_the_bytes_of_draws_drawn_one_by_one() {
    let joined = scene(nothing);
    // Finished after every draw: each drawn alone, state changes or not.
    let finished = scene(finish_each);
    // On the generic path, in a child process: no draw waits at all.
    let out = std::env::temp_dir().join(format!("softgl-pending-scene-{}.rgba", std::process::id()));
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "scene_on_the_generic_path", "--ignored", "--test-threads", "1"])
        .env("SOFTGL_GENERIC", "1")
        .env(SCENE_OUT, &out)
        .status()
        .unwrap();
    assert!(status.success(), "the child process failed");
    let generic = std::fs::read(&out).unwrap();
    let _ = std::fs::remove_file(&out);
    // The scene draws something over most of the frame.
    let background = [26u8, 51, 77, 255];
    let drawn = joined.chunks(4).filter(|p| *p != background).count();
    assert!(drawn > (SIZE * SIZE / 3) as usize, "only {drawn} pixels drawn");
    for (name, other) in [("finished after every draw", &finished), ("on the generic path", &generic)] {
        let differing = joined.chunks(4).zip(other.chunks(4)).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0, "{differing} pixels differ between joined draws and draws {name}");
    }
}

/// A quad strip over the whole view in red, left waiting.
fn red_strip(off: &Offscreen) {
    off.pixel_projection();
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUAD_STRIP);
    for (x, y) in [(0.0, 0.0), (0.0, SIZE as f32), (SIZE as f32, 0.0), (SIZE as f32, SIZE as f32)] {
        glVertex2f(x, y);
    }
    glEnd();
}

fn centre(buf: &[u8]) -> [u8; 4] {
    let i = ((SIZE / 2 * SIZE + SIZE / 2) * 4) as usize;
    [buf[i], buf[i + 1], buf[i + 2], buf[i + 3]]
}

#[test]
fn every_read_of_the_buffer_sees_the_draws_before_it() {
    let reads: [(&str, fn(&Offscreen) -> [u8; 4]); 6] = [
        ("any other command outside a block (glClearColor)", |off| {
            glClearColor(0.0, 0.0, 0.0, 0.0);
            centre(&off.buf)
        }),
        ("glFinish", |off| {
            glFinish();
            centre(&off.buf)
        }),
        ("glFlush", |off| {
            glFlush();
            centre(&off.buf)
        }),
        ("glReadPixels", |_| {
            let mut p = [0u8; 4];
            unsafe { glReadPixels(SIZE / 2, SIZE / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.as_mut_ptr().cast()) };
            p
        }),
        ("OSMesaGetColorBuffer", |off| {
            let (mut w, mut h, mut f, mut p) = (0, 0, 0, std::ptr::null_mut());
            assert_eq!(unsafe { OSMesaGetColorBuffer(off.ctx, &mut w, &mut h, &mut f, &mut p) }, 1);
            centre(&off.buf)
        }),
        ("OSMesaMakeCurrent(NULL)", |off| {
            assert_eq!(unsafe { OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) }, 1);
            centre(&off.buf)
        }),
    ];
    for (name, read) in reads {
        let off = Offscreen::new(SIZE, SIZE);
        red_strip(&off);
        assert_eq!(read(&off), [255, 0, 0, 255], "{name} does not see the draw before it");
    }
}

#[test]
fn a_destroyed_context_writes_nothing_more_to_its_buffer() {
    let mut off = Offscreen::new(SIZE, SIZE);
    red_strip(&off);
    OSMesaDestroyContext(off.ctx);
    // The caller may release the buffer now; the draw left waiting was
    // dropped, not drawn.
    assert!(off.buf.iter().all(|&b| b == 0));
    off.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
}

/// Polygons in line mode draw only their own edges (§3.5.4, the edge
/// flags of a polygon's fan), however many are drawn in a row.
#[test]
fn polygons_in_line_mode_drawn_in_a_row_show_no_inner_diagonal() {
    let off = Offscreen::new(SIZE, SIZE);
    off.pixel_projection();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (x0, y0) in [(10.5f32, 10.5f32), (50.5, 50.5)] {
        glBegin(GL_POLYGON);
        for (dx, dy) in [(0.0, 0.0), (30.0, 0.0), (30.0, 30.0), (0.0, 30.0)] {
            glVertex2f(x0 + dx, y0 + dy);
        }
        glEnd();
    }
    for (x0, y0) in [(10, 10), (50, 50)] {
        assert_eq!(off.pixel(x0 + 15, y0), [255; 4], "the bottom edge of the polygon at ({x0}, {y0})");
        assert_eq!(off.pixel(x0 + 15, y0 + 15), [0; 4], "an inner diagonal in the polygon at ({x0}, {y0})");
    }
}
