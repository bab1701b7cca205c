//! Random command sequences through the C ABI: wrong enums, absurd sizes,
//! NaN and infinities, NULL and short buffers, calls inside glBegin/glEnd.
//! Nothing may crash or hang, every glGetError code must be one the spec
//! defines, and the context must still draw correctly afterwards.

mod common;
use common::*;
use softgl::*;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        (self.next() >> 11) % n
    }
    fn int(&mut self) -> i32 {
        match self.below(6) {
            0 => 0,
            1 => -1,
            2 => i32::MAX,
            3 => i32::MIN,
            4 => self.below(64) as i32,
            _ => self.next() as i32,
        }
    }
    fn float(&mut self) -> f32 {
        match self.below(8) {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => -1e30,
            3 => 1e30,
            4 => 0.0,
            _ => (self.below(2000) as f32 - 1000.0) / 100.0,
        }
    }
    /// A GL enum: usually a real one, sometimes garbage.
    fn enumerant(&mut self) -> GLenum {
        const REAL: [GLenum; 36] = [
            GL_TEXTURE_2D, GL_BLEND, GL_DEPTH_TEST, GL_RGBA, GL_RGB, GL_UNSIGNED_BYTE, GL_FLOAT, GL_TRIANGLES, GL_QUADS,
            GL_LINES, GL_POINTS, GL_POLYGON, GL_SRC_ALPHA, GL_ONE, GL_LESS, GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE,
            GL_LIGHTING, GL_LIGHT0, GL_FOG, GL_ARRAY_BUFFER, GL_COMBINE, GL_DOT3_RGB_EXT, GL_COMPILE_AND_EXECUTE,
            GL_ACCUM, GL_RETURN, GL_COLOR, GL_DEPTH, GL_STENCIL, GL_MAP_COLOR, GL_PIXEL_MAP_R_TO_R, GL_MAP1_VERTEX_3,
            GL_FILL, GL_SELECT, GL_FEEDBACK,
        ];
        if self.below(4) == 0 {
            self.next() as GLenum
        } else {
            REAL[self.below(REAL.len() as u64) as usize]
        }
    }
}

const ERRORS: [GLenum; 7] =
    [GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY];

#[test]
fn twenty_thousand_random_calls_never_crash_and_leave_a_working_context() {
    let o = Offscreen::new(16, 16);
    let mut r = Rng(0xabad_cafe_0bad_f00d);
    let mut scratch = vec![0u8; 4096];
    let floats = [0.5f32; 64];
    for _ in 0..20_000 {
        let (e1, e2, e3) = (r.enumerant(), r.enumerant(), r.enumerant());
        let (i1, i2) = (r.int(), r.int());
        let (f1, f2, f3) = (r.float(), r.float(), r.float());
        let p = if r.below(3) == 0 { std::ptr::null_mut() } else { scratch.as_mut_ptr() };
        let fp = if r.below(3) == 0 { std::ptr::null() } else { floats.as_ptr() };
        unsafe {
            match r.below(54) {
                0 => glEnable(e1),
                1 => glDisable(e1),
                2 => glBegin(e1),
                3 => glEnd(),
                4 => glVertex3f(f1, f2, f3),
                5 => glColor4f(f1, f2, f3, f1),
                6 => glTexCoord2f(f1, f2),
                7 => glNormal3f(f1, f2, f3),
                8 => glBlendFunc(e1, e2),
                9 => glDepthFunc(e1),
                10 => glMatrixMode(e1),
                11 => glPushMatrix(),
                12 => glPopMatrix(),
                13 => glRotatef(f1, f2, f3, f1),
                14 => glFrustum(f1 as f64, f2 as f64, f3 as f64, f1 as f64, f2 as f64, f3 as f64),
                15 => glViewport(i1 % 64, i2 % 64, r.int(), r.int()),
                16 => glScissor(i1, i2, r.int(), r.int()),
                17 => glTexImage2D(e1, i1 % 20, e2 as i32, i1 % 70, i2 % 70, r.int() % 3, e3, GL_UNSIGNED_BYTE, p.cast()),
                18 => glTexParameteri(e1, e2, i1),
                19 => glTexEnvf(e1, e2, f1),
                20 => glBindTexture(e1, i1 as u32),
                21 => glReadPixels(i1 % 32, i2 % 32, r.int() % 32, r.int() % 32, e1, e2, p.cast()),
                22 => glDrawArrays(e1, i1, i2 % 5000),
                23 => glVertexPointer(i1 % 5, e1, i2 % 64, fp.cast()),
                24 => glEnableClientState(e1),
                25 => glClear(i1 as u32),
                26 => glLightfv(e1, e2, fp),
                27 => glMaterialfv(e1, e2, fp),
                28 => glFogf(e1, f1),
                29 => glPushAttrib(i1 as u32),
                30 => glPopAttrib(),
                31 => glBindBuffer(e1, i1 as u32),
                32 => glBufferData(e1, (i1 % 5000) as isize, p.cast(), e2),
                33 => glDrawElements(e1, i1 % 100, e2, p.cast()),
                34 => glBitmap(i1 % 40, i2 % 40, f1, f2, f3, f1, p.cast()),
                35 => glDrawPixels(i1 % 40, i2 % 40, e1, e2, p.cast()),
                36 => glRasterPos3f(f1, f2, f3),
                37 => glPolygonMode(e1, e2),
                38 => glClipPlane(e1, [f1 as f64, f2 as f64, f3 as f64, 1.0].as_ptr()),
                39 => glNewList(1 + r.below(4) as u32, if r.below(2) == 0 { GL_COMPILE } else { e1 }),
                40 => glEndList(),
                41 => {
                    // Only outside a list: a list calling itself twice would
                    // recurse exponentially (legal, and as slow in any GL).
                    let mut compiling = 0;
                    glGetIntegerv(GL_LIST_INDEX, &mut compiling);
                    if compiling == 0 {
                        glCallList(r.below(6) as u32);
                    }
                }
                42 => glDeleteLists(r.below(6) as u32, i1 % 8),
                43 => {
                    let _ = glGenLists(i1 % 4);
                }
                44 => glAccum(e1, f1),
                45 => glCopyPixels(i1 % 32, i2 % 32, r.int() % 32, r.int() % 32, e1),
                46 => glPixelTransferf(e1, f1),
                47 => glPixelMapfv(e1, i1 % 17, fp),
                48 => glMap1f(e1, f1, f2, i1 % 8, i2 % 10, fp),
                49 => glEvalMesh2(e1, i1 % 9, i2 % 9, r.int() % 9, r.int() % 9),
                50 => glMapGrid2f(i1 % 9, f1, f2, i2 % 9, f3, f1),
                51 => {
                    // The buffers hold at most 1024 values of `scratch`;
                    // render mode goes back to GL_RENDER before it is freed.
                    let n = i1 % 1025;
                    if r.below(2) == 0 {
                        glSelectBuffer(n, p.cast());
                    } else {
                        glFeedbackBuffer(n, e1, p.cast());
                    }
                }
                52 => {
                    let _ = glRenderMode(e1);
                }
                53 => glPushName(i1 as u32),
                _ => glTexGeni(e1, e2, i1),
            }
        }
        let err = glGetError();
        assert!(ERRORS.contains(&err), "glGetError returned {err:#x}");
        // Nothing here allocates enough to run out of memory: this code is
        // what the panic boundary records for a caught panic, i.e. a bug.
        assert_ne!(err, GL_OUT_OF_MEMORY, "a command panicked");
    }
    // Whatever state was left: close any glBegin and list, back to
    // rendering, reset, and draw.
    glEnd();
    glEndList();
    glRenderMode(GL_RENDER);
    while glGetError() != GL_NO_ERROR {}
    for _ in 0..40 {
        glPopAttrib();
    }
    for cap in [GL_BLEND, GL_DEPTH_TEST, GL_TEXTURE_2D, GL_LIGHTING, GL_FOG, GL_SCISSOR_TEST, GL_CULL_FACE, GL_ALPHA_TEST, GL_STENCIL_TEST] {
        glDisable(cap);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glColorMask(1, 1, 1, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glViewport(0, 0, 16, 16);
    for c in 0..6 {
        glDisable(GL_CLIP_PLANE0 + c);
    }
    o.pixel_projection();
    // The clean-up itself records errors (popping an empty stack, ...).
    while glGetError() != GL_NO_ERROR {}
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(0.0, 1.0, 0.0, 1.0);
    quad(0.0, 0.0, 16.0, 16.0, 0.0);
    assert_eq!(o.pixel(8, 8), [0, 255, 0, 255]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}
