//! Display lists (GL 1.5 §5.4) through the C ABI: a scene drawn directly
//! and from a list gives the same bytes; what a list copies at compile time
//! (arrays, images under the pixel-store state of that moment) and what
//! executes at once; `glCallLists` with every type and the list base;
//! nesting; names; and the errors.

mod common;
use common::*;
use softgl::*;

const W: i32 = 48;
const H: i32 = 40;

/// Client memory the scene reads: vertex arrays, an index array, a
/// texture, a bitmap, a pixel image and a stipple. The test changes it
/// after compiling, so a list that kept pointers instead of copies shows.
struct Memory {
    positions: Vec<f32>,
    colors: Vec<u8>,
    indices: Vec<u16>,
    texture: Vec<u8>,
    bitmap: Vec<u8>,
    image: Vec<u8>,
    stipple: Vec<u8>,
}

impl Memory {
    fn new() -> Self {
        let mut positions = Vec::new();
        let mut colors = Vec::new();
        for i in 0..12 {
            let a = i as f32 * 0.52;
            positions.extend_from_slice(&[24.0 + 18.0 * a.cos(), 20.0 + 15.0 * a.sin(), -0.2]);
            colors.extend_from_slice(&[(i * 20) as u8, 255 - (i * 17) as u8, 90, 200]);
        }
        let texture = (0..8 * 8).flat_map(|i| [(i * 4) as u8, 255 - (i * 3) as u8, ((i % 8) * 30) as u8, 255]).collect();
        Memory {
            positions,
            colors,
            indices: vec![0, 2, 4, 1, 5, 9, 3, 7, 11, 6, 8, 10],
            texture,
            // Four rows of one byte each, padded to GL_UNPACK_ALIGNMENT 4.
            bitmap: [0b1010_0000u8, 0b0101_0000, 0b1111_0000, 0b1001_0000].iter().flat_map(|&r| [r, 0, 0, 0]).collect(),
            image: (0..6 * 3 * 4).map(|i| (i * 11) as u8).collect(),
            stipple: (0..128).map(|i| if i % 8 < 4 { 0xAA } else { 0x55 }).collect(),
        }
    }

    fn scramble(&mut self) {
        for v in self.positions.iter_mut() {
            *v = -1.0e6;
        }
        for b in self
            .colors
            .iter_mut()
            .chain(self.texture.iter_mut())
            .chain(self.bitmap.iter_mut())
            .chain(self.image.iter_mut())
            .chain(self.stipple.iter_mut())
        {
            *b = 0;
        }
        self.indices.iter_mut().for_each(|i| *i = 0);
    }
}

/// Clears to `clear` and depth, sets a pixel projection and the depth test.
unsafe fn start_frame(clear: [f32; 4]) {
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
}

/// A scene that touches most kinds of compiled command: state, matrices,
/// lighting, a texture upload under unusual unpack modes, immediate mode,
/// every array draw, pixels, bitmaps, stipple and attribute stacks.
unsafe fn scene(m: &Memory) {
    start_frame([0.1, 0.2, 0.3, 1.0]);

    // A lit, rotated quad.
    glPushMatrix();
    glTranslatef(12.0, 12.0, 0.0);
    glRotatef(20.0, 0.0, 0.0, 1.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let pos = [0.3f32, 0.5, 1.0, 0.0];
    glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr());
    let diffuse = [0.9f32, 0.6, 0.2, 1.0];
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse.as_ptr());
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.3, 1.0);
    glVertex2f(-8.0, -8.0);
    glVertex2f(8.0, -8.0);
    glNormal3f(0.4, 0.0, 1.0);
    glVertex2f(8.0, 8.0);
    glVertex2f(-8.0, 8.0);
    glEnd();
    glDisable(GL_LIGHTING);
    glPopMatrix();

    // A texture uploaded with a row length and skips, then drawn.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 8);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as GLint, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, m.texture.as_ptr().cast());
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as GLint);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as GLint);
    glColor3f(1.0, 0.9, 0.8);
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord2f(0.0, 0.0);
    glVertex3f(28.0, 2.0, 0.1);
    glTexCoord2f(1.0, 0.0);
    glVertex3f(46.0, 2.0, 0.1);
    glTexCoord2f(0.0, 1.0);
    glVertex3f(28.0, 18.0, 0.1);
    glTexCoord2f(1.0, 1.0);
    glVertex3f(46.0, 18.0, 0.1);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    // Arrays: glDrawArrays, glDrawElements, glArrayElement.
    glVertexPointer(3, GL_FLOAT, 0, m.positions.as_ptr().cast());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, m.colors.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDrawArrays(GL_LINE_LOOP, 0, 12);
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, m.indices.as_ptr().cast());
    glBegin(GL_POINTS);
    for i in [1, 4, 7] {
        glArrayElement(i);
    }
    glEnd();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_BLEND);

    // Pixels and a bitmap at the raster position, a stippled polygon.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_DEPTH_TEST);
    glRasterPos2i(2, 30);
    glDrawPixels(6, 3, GL_RGBA, GL_UNSIGNED_BYTE, m.image.as_ptr().cast());
    glColor3f(1.0, 1.0, 0.0);
    glRasterPos2i(10, 30);
    glBitmap(4, 4, 0.0, 0.0, 5.0, 0.0, m.bitmap.as_ptr());
    glBitmap(4, 4, 0.0, 0.0, 5.0, 0.0, m.bitmap.as_ptr());
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(m.stipple.as_ptr());
    glColor3f(0.0, 1.0, 1.0);
    glRectf(30.0, 24.0, 46.0, 38.0);
    glPopAttrib();
}

fn frame(o: &Offscreen) -> image::RgbaImage {
    glFinish();
    let img = image::RgbaImage::from_raw(o.width as u32, o.height as u32, o.buf.clone()).expect("RGBA buffer");
    image::imageops::flip_vertical(&img)
}

/// Fails with the count and first differing pixel, and writes expected,
/// actual and diff images beside each other, when `actual` is not
/// byte-identical to `expected`.
fn assert_same(what: &str, expected: &image::RgbaImage, actual: &image::RgbaImage) {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("display_lists").join(what.replace(' ', "_"));
    if let Err(msg) = softgl_tools::images::check(what, expected, actual, 0, &dir) {
        panic!("{msg}");
    }
}

#[test]
fn a_scene_from_a_list_matches_the_scene_drawn_directly_even_after_its_client_memory_changes() {
    let o = Offscreen::new(W, H);
    let mut m = Memory::new();
    unsafe { scene(&m) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    let direct = frame(&o);
    assert!(direct.pixels().any(|p| *p != direct.get_pixel(0, 0).to_owned()), "the scene draws something");

    for mode in [GL_COMPILE, GL_COMPILE_AND_EXECUTE] {
        let o = Offscreen::new(W, H);
        glNewList(1, mode);
        unsafe { scene(&m) };
        glEndList();
        assert_eq!(glGetError(), GL_NO_ERROR);
        if mode == GL_COMPILE_AND_EXECUTE {
            assert_same("compile and execute draws as it compiles", &direct, &frame(&o));
        } else {
            assert!(o.buf.iter().all(|&b| b == 0), "COMPILE alone draws nothing");
        }
        // The list holds copies: scrambled client memory and reset pixel
        // stores change nothing.
        let saved = Memory::new();
        m.scramble();
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glCallList(1);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_same(&format!("list compiled in mode {mode:#x} replays the direct frame"), &direct, &frame(&o));
        m = saved;
    }
}

#[test]
fn call_lists_reads_every_type_and_adds_the_list_base() {
    let o = Offscreen::new(8, 1);
    o.pixel_projection();
    // Lists 10..=17 each paint pixel x = list - 10.
    let first = glGenLists(8);
    assert!(first >= 1);
    glListBase(first);
    for k in 0..8u32 {
        glNewList(first + k, GL_COMPILE);
        glColor3ub(255, (k * 30) as u8, 0);
        quad(k as f32, 0.0, k as f32 + 1.0, 1.0, 0.0);
        glEndList();
    }
    let painted = |o: &Offscreen| (0..8).filter(|&x| o.pixel(x, 0)[0] == 255).collect::<Vec<_>>();
    let clear = || {
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT);
    };
    unsafe {
        clear();
        glCallLists(2, GL_UNSIGNED_BYTE, [1u8, 3].as_ptr().cast());
        assert_eq!(painted(&o), vec![1, 3]);
        clear();
        glCallLists(2, GL_SHORT, [0i16, 7].as_ptr().cast());
        assert_eq!(painted(&o), vec![0, 7]);
        clear();
        glCallLists(1, GL_FLOAT, [5.0f32].as_ptr().cast());
        assert_eq!(painted(&o), vec![5]);
        clear();
        // GL_2_BYTES: (b0 << 8) + b1.
        glCallLists(1, GL_2_BYTES, [0u8, 6].as_ptr().cast());
        glCallLists(1, GL_4_BYTES, [0u8, 0, 0, 2].as_ptr().cast());
        assert_eq!(painted(&o), vec![2, 6]);
        clear();
        // A signed offset below the base.
        glListBase(first + 4);
        glCallLists(1, GL_BYTE, [-4i8].as_ptr().cast());
        glCallLists(1, GL_INT, [-3i32].as_ptr().cast());
        assert_eq!(painted(&o), vec![0, 1]);
        assert_eq!(glGetError(), GL_NO_ERROR);
        glCallLists(1, GL_DOUBLE, [0.0f64].as_ptr().cast());
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glCallLists(-1, GL_BYTE, [0u8].as_ptr().cast());
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glCallLists(3, GL_BYTE, std::ptr::null());
        assert_eq!(glGetError(), GL_NO_ERROR);
    }
}

#[test]
fn a_compiled_call_lists_keeps_its_names_but_uses_the_base_of_its_execution() {
    let o = Offscreen::new(4, 1);
    o.pixel_projection();
    for k in 0..4u32 {
        glNewList(100 + k, GL_COMPILE);
        quad(k as f32, 0.0, k as f32 + 1.0, 1.0, 0.0);
        glEndList();
    }
    let mut names = [0u8, 1];
    glNewList(1, GL_COMPILE);
    unsafe { glCallLists(2, GL_UNSIGNED_BYTE, names.as_ptr().cast()) };
    glEndList();
    names = [3, 3];
    let _ = names;
    glColor3f(1.0, 1.0, 1.0);
    glListBase(102);
    glCallList(1);
    let lit: Vec<_> = (0..4).filter(|&x| o.pixel(x, 0)[0] == 255).collect();
    assert_eq!(lit, vec![2, 3]);
}

#[test]
fn list_base_is_compiled_and_saved_by_the_list_bit() {
    let _o = Offscreen::new(1, 1);
    let base = || {
        let mut v = -1;
        unsafe { glGetIntegerv(GL_LIST_BASE, &mut v) };
        v
    };
    glNewList(5, GL_COMPILE);
    glListBase(77);
    glEndList();
    assert_eq!(base(), 0, "compiled, not executed");
    glCallList(5);
    assert_eq!(base(), 77);
    glPushAttrib(GL_LIST_BIT);
    glListBase(3);
    glPopAttrib();
    assert_eq!(base(), 77);
}

#[test]
fn commands_the_spec_executes_at_once_are_not_compiled() {
    let _o = Offscreen::new(1, 1);
    glNewList(1, GL_COMPILE);
    // Client state, pixel store, object names and queries act now.
    glEnableClientState(GL_VERTEX_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    let mut tex = 0;
    let mut v = 0;
    unsafe {
        glGenTextures(1, &mut tex);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &mut v);
    }
    assert_eq!(v, 2);
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
    let mut index = 0;
    let mut mode = 0;
    unsafe {
        glGetIntegerv(GL_LIST_INDEX, &mut index);
        glGetIntegerv(GL_LIST_MODE, &mut mode);
    }
    assert_eq!((index, mode as GLenum), (1, GL_COMPILE));
    // Compiled state changes do not happen yet.
    glEnable(GL_BLEND);
    assert_eq!(glIsEnabled(GL_BLEND), GL_FALSE);
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glCallList(1);
    assert_eq!(glIsEnabled(GL_BLEND), GL_TRUE);
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE, "client state was not compiled");
    unsafe { glGetIntegerv(GL_UNPACK_ALIGNMENT, &mut v) };
    assert_eq!(v, 4, "pixel store was not compiled");
    unsafe { glGetIntegerv(GL_LIST_INDEX, &mut index) };
    assert_eq!(index, 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn errors_of_compiled_commands_arise_when_the_list_executes() {
    let _o = Offscreen::new(1, 1);
    glNewList(1, GL_COMPILE);
    glEnable(0xDEAD);
    glEndList();
    assert_eq!(glGetError(), GL_NO_ERROR);
    glCallList(1);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // A command that is illegal inside glBegin/glEnd, in a list called
    // there, errs at that point and the rest of the list still runs.
    glNewList(2, GL_COMPILE);
    glEnable(GL_BLEND);
    glVertex2f(0.0, 0.0);
    glEndList();
    glBegin(GL_POINTS);
    glCallList(2);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glIsEnabled(GL_BLEND), GL_FALSE);
}

#[test]
fn list_names_are_generated_contiguously_tested_and_deleted() {
    let _o = Offscreen::new(1, 1);
    assert_eq!(glGenLists(0), 0);
    let a = glGenLists(3);
    assert_eq!(glIsList(a), GL_TRUE, "glGenLists makes empty lists");
    assert_eq!(glIsList(a + 2), GL_TRUE);
    assert_eq!(glIsList(a + 3), GL_FALSE);
    let b = glGenLists(2);
    assert!(b >= a + 3, "a new range does not overlap the old");
    glDeleteLists(a + 1, 1);
    assert_eq!(glIsList(a + 1), GL_FALSE);
    // A gap of one does not hold a range of two.
    let c = glGenLists(2);
    assert!(c > b + 1 || c + 1 < a, "got {c} with {a}, {b}");
    glDeleteLists(0, i32::MAX);
    assert_eq!(glIsList(a), GL_FALSE);
    assert_eq!(glIsList(c), GL_FALSE);
    glCallList(a);
    assert_eq!(glGetError(), GL_NO_ERROR, "calling an undefined list does nothing");
    assert_eq!(glGenLists(-1), 0);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glDeleteLists(1, -1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(glGenLists(i32::MAX), 0);
    assert_eq!(glGetError(), GL_OUT_OF_MEMORY);
}

#[test]
fn new_list_and_end_list_errors_follow_the_spec() {
    let _o = Offscreen::new(1, 1);
    glNewList(0, GL_COMPILE);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glNewList(1, GL_RENDER);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glEndList();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glNewList(1, GL_COMPILE);
    glNewList(2, GL_COMPILE);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glEndList();
    assert_eq!(glIsList(1), GL_TRUE);
    assert_eq!(glIsList(2), GL_FALSE);
    glBegin(GL_POINTS);
    glNewList(3, GL_COMPILE);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glIsList(3), GL_FALSE);
}

#[test]
fn a_list_replaces_its_old_definition_only_at_end_list() {
    let o = Offscreen::new(3, 1);
    o.pixel_projection();
    glColor3f(1.0, 1.0, 1.0);
    let lit = |o: &Offscreen| (0..3).filter(|&x| o.pixel(x, 0)[0] == 255).collect::<Vec<_>>();
    glNewList(1, GL_COMPILE);
    quad(0.0, 0.0, 1.0, 1.0, 0.0);
    glEndList();
    // While the new list 1 compiles and executes, its glCallList(1) runs
    // the old definition: pixel 0.
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glCallList(1);
    quad(2.0, 0.0, 3.0, 1.0, 0.0);
    glEndList();
    assert_eq!(lit(&o), vec![0, 2]);
    // Afterwards the name means the new list, which calls itself until the
    // nesting limit and paints pixel 2 only.
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    assert_eq!(lit(&o), vec![2]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn calls_nested_deeper_than_max_list_nesting_are_ignored() {
    let _o = Offscreen::new(1, 1);
    let mut max = 0;
    unsafe { glGetIntegerv(GL_MAX_LIST_NESTING, &mut max) };
    assert!(max >= 64);
    // List k translates by 1 and calls list k + 1: a chain longer than
    // the limit runs exactly `max` levels.
    let depth = max as u32 + 5;
    for k in 1..=depth {
        glNewList(k, GL_COMPILE);
        glMatrixMode(GL_MODELVIEW);
        glTranslatef(1.0, 0.0, 0.0);
        glCallList(k + 1);
        glEndList();
    }
    glLoadIdentity();
    glCallList(1);
    let mut m = [0f32; 16];
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], max as f32);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // A list calling itself stops at the same limit.
    glNewList(1000, GL_COMPILE);
    glTranslatef(1.0, 0.0, 0.0);
    glCallList(1000);
    glEndList();
    glLoadIdentity();
    glCallList(1000);
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], max as f32);
}

#[test]
fn proxy_texture_images_execute_at_once() {
    let _o = Offscreen::new(1, 1);
    glNewList(1, GL_COMPILE);
    unsafe { glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA as GLint, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null()) };
    glEndList();
    let mut w = 0;
    unsafe { glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &mut w) };
    assert_eq!(w, 64);
}

/// Blocks of vertex commands, the kind a list replays and immediate mode
/// records as one draw: every independent mode, each with more vertices
/// than one chunk of the draw and a last primitive cut short, and every
/// current-attribute command mattering to the image (lighting reads the
/// normals; unlit, the colour sum, the fog coordinates and the texture
/// coordinates of a texture show); then a strip, a block with
/// `glMaterial` half-way, which both execute command by command from there,
/// and a block of more commands than immediate mode records at once.
/// `one_by_one`: `GL_COLOR_MATERIAL` is on, tracking the back emission,
/// which neither one-sided lighting nor unlit drawing reads, so that
/// immediate mode executes every block command by command.
unsafe fn vertex_blocks(lit: bool, one_by_one: bool) {
    start_frame([0.0, 0.0, 0.0, 1.0]);
    // The last primitive drawn at a pixel shows (a block's vertices lie
    // in 8 × 8 pixels, so with the depth test the nearest of hundreds would).
    glDisable(GL_DEPTH_TEST);
    if one_by_one {
        glColorMaterial(GL_BACK, GL_EMISSION);
        glEnable(GL_COLOR_MATERIAL);
    }
    if lit {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        let position = [0.3f32, 0.5, 1.0, 0.0];
        glLightfv(GL_LIGHT0, GL_POSITION, position.as_ptr());
    } else {
        glEnable(GL_COLOR_SUM);
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR as i32);
        glFogf(GL_FOG_START, 0.0);
        glFogf(GL_FOG_END, 6000.0);
        glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as i32);
        let texels: Vec<u8> = (0..16 * 4).map(|i| (i * 37 % 251) as u8).collect();
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8 as i32, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.as_ptr().cast());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
        glEnable(GL_TEXTURE_2D);
    }
    let mut seed = 12345u32;
    let mut random = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32
    };
    let vertices = 4092 + 4092 / 2 + 3;
    // Seven commands a vertex: the last block passes the record's limit.
    let past_limit = softgl::vertex::deferred::RECORD_LIMIT / 7 + 3000;
    for (k, mode) in [GL_POINTS, GL_LINES, GL_TRIANGLES, GL_QUADS, GL_TRIANGLE_STRIP, GL_TRIANGLES, GL_TRIANGLES].into_iter().enumerate() {
        let (x0, y0) = (random() * (W - 8) as f32, random() * (H - 8) as f32);
        glBegin(mode);
        let count = match k {
            4 => 40,
            6 => past_limit + 1,
            _ => vertices,
        };
        for i in 0..count {
            if k == 5 && i == count / 2 {
                let red = [1.0f32, 0.0, 0.0, 1.0];
                glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red.as_ptr());
            }
            glColor4f(random(), random(), random(), 1.0);
            glSecondaryColor3f(random() * 0.3, random() * 0.3, 0.0);
            glNormal3f(random() - 0.5, random() - 0.5, 1.0);
            glTexCoord2f(random(), random());
            glMultiTexCoord2f(GL_TEXTURE0, random(), random());
            glFogCoordf(i as f32);
            // The block with glMaterial moves across the frame, so that
            // what it draws before the material changes shows.
            let x = if k == 5 { (W - 8) as f32 * i as f32 / count as f32 } else { x0 };
            glVertex3f(x + random() * 8.0, y0 + random() * 8.0, random() - 0.5);
        }
        glEnd();
    }
}

/// The current values a block leaves, as queries read them.
fn current_values() -> Vec<f32> {
    let mut all = Vec::new();
    for (name, n) in [(GL_CURRENT_COLOR, 4), (GL_CURRENT_SECONDARY_COLOR, 4), (GL_CURRENT_NORMAL, 3), (GL_CURRENT_TEXTURE_COORDS, 4), (GL_CURRENT_FOG_COORDINATE, 1)] {
        let mut v = [0.0f32; 4];
        unsafe { glGetFloatv(name, v.as_mut_ptr()) };
        all.extend_from_slice(&v[..n]);
    }
    all
}

/// [`vertex_blocks`] drawn in immediate mode on a new context: the image
/// and the current values left.
fn vertex_blocks_drawn(lit: bool, one_by_one: bool) -> (image::RgbaImage, Vec<f32>) {
    let o = Offscreen::new(W, H);
    unsafe { vertex_blocks(lit, one_by_one) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    (frame(&o), current_values())
}

#[test]
fn vertex_blocks_from_a_list_draw_the_bytes_and_leave_the_current_values_of_immediate_mode() {
    for lit in [false, true] {
        let (direct, current) = vertex_blocks_drawn(lit, true);
        let o = Offscreen::new(W, H);
        glNewList(1, GL_COMPILE);
        unsafe { vertex_blocks(lit, false) };
        glEndList();
        // The compiled glTexImage2D and state run on replay; start from
        // the defaults again, as the direct frame did.
        glCallList(1);
        assert_eq!(glGetError(), GL_NO_ERROR);
        let what = format!("vertex blocks from a list, lit {lit}");
        assert_same(&what, &direct, &frame(&o));
        assert_eq!(current_values(), current, "{what}: current values");
    }
}

#[test]
fn vertex_blocks_recorded_in_immediate_mode_draw_the_bytes_and_leave_the_current_values_of_executing_them_one_by_one() {
    for lit in [false, true] {
        let (one_by_one, current) = vertex_blocks_drawn(lit, true);
        let (recorded, recorded_current) = vertex_blocks_drawn(lit, false);
        let what = format!("vertex blocks recorded, lit {lit}");
        assert_same(&what, &one_by_one, &recorded);
        assert_eq!(recorded_current, current, "{what}: current values");
    }
}
