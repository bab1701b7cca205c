//! Shared set-up for the integration tests: an OSMesa context on a buffer
//! owned by the test, driven through the C ABI exactly as C would.
#![allow(dead_code)]

use softgl::*;

/// A current context rendering into `buf` (RGBA, unsigned bytes, bottom-up).
pub struct Offscreen {
    pub ctx: OSMesaContext,
    pub buf: Vec<u8>,
    pub width: i32,
    pub height: i32,
}

impl Offscreen {
    pub fn new(width: i32, height: i32) -> Self {
        Self::with_format(OSMESA_RGBA, 24, 8, width, height)
    }

    pub fn with_format(format: GLenum, depth: i32, stencil: i32, width: i32, height: i32) -> Self {
        let ctx = OSMesaCreateContextExt(format, depth, stencil, 0, std::ptr::null_mut());
        assert!(!ctx.is_null(), "context creation failed");
        let channels = if format == OSMESA_RGB || format == OSMESA_BGR { 3 } else { 4 };
        let mut buf = vec![0u8; (width * height) as usize * channels];
        let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, width, height) };
        assert_eq!(ok, 1, "make current failed");
        Offscreen { ctx, buf, width, height }
    }

    /// Pixel (x, y), y counted from the bottom, as RGBA.
    pub fn pixel(&self, x: i32, y: i32) -> [u8; 4] {
        glFinish();
        let i = ((y * self.width + x) * 4) as usize;
        [self.buf[i], self.buf[i + 1], self.buf[i + 2], self.buf[i + 3]]
    }

    /// Sets up a pixel-exact 2D projection: one unit per pixel.
    pub fn pixel_projection(&self) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0.0, self.width as f64, 0.0, self.height as f64, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
    }
}

impl Drop for Offscreen {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

pub fn quad(x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/// A new RGBA texture object of `width` × `height` texels (rows bottom
/// up), bound to `GL_TEXTURE_2D` of the active unit and enabled there, with
/// `filter` for both filters and `env_mode` as its unit's environment.
pub fn texture_2d(width: i32, height: i32, texels: &[u8], filter: GLenum, env_mode: GLenum) -> u32 {
    assert_eq!(texels.len(), (width * height * 4) as usize);
    let mut name = 0;
    unsafe { glGenTextures(1, &mut name) };
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter as i32);
    unsafe { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as i32, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.as_ptr().cast()) };
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env_mode as i32);
    glEnable(GL_TEXTURE_2D);
    name
}

/// Numbers in [0, 1) from a fixed seed (a 64-bit linear congruential
/// generator's top bits), for test scenes that must be the same every run.
pub fn uniform_from(seed: u64) -> impl FnMut() -> f32 {
    let mut s = seed;
    move || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 33) as f32 / (1u64 << 31) as f32
    }
}

/// A pixel-exact context of `width` × `height` on two threads, depth-tested
/// and blended (so both the order of fragments and which ones pass
/// matter), drawing coloured vertex arrays: the set-up of the tests that
/// compare ways of sharing a draw between threads. (Each such test file is
/// a process of its own, so `SOFTGL_THREADS=2` set here holds for every
/// draw in it.)
pub fn two_thread_blended_arrays(width: i32, height: i32) -> Offscreen {
    std::env::set_var("SOFTGL_THREADS", "2");
    let off = Offscreen::new(width, height);
    off.pixel_projection();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    off
}
