//! The accumulation buffer (GL 1.5 §4.2.4) through the C ABI: every
//! `glAccum` operation against the spec's real-number arithmetic, the
//! scissor box and colour mask, `glClearAccum` and its queries, attribute
//! stacks, and the errors.

use softgl::*;

const W: i32 = 16;
const H: i32 = 8;

/// A current RGBA context with a 16-bit accumulation buffer (or none).
struct Accum {
    ctx: OSMesaContext,
    buf: Vec<u8>,
}

impl Accum {
    fn new(accum_bits: i32) -> Self {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, accum_bits, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; (W * H * 4) as usize];
        assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, H) }, 1);
        Accum { ctx, buf }
    }

    fn pixel(&self, x: i32, y: i32) -> [u8; 4] {
        glFinish();
        let i = ((y * W + x) * 4) as usize;
        self.buf[i..i + 4].try_into().unwrap()
    }
}

impl Drop for Accum {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

fn clear_to(rgba: [f32; 4]) {
    glClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
    glClear(GL_COLOR_BUFFER_BIT);
}

/// The 8-bit value the spec's arithmetic gives for a real result `v`
/// (clamped to [0, 1], then round to nearest, §2.14.9).
fn fixed(v: f64) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

#[test]
fn accumulation_bits_are_reported_only_when_asked_for() {
    let mut bits = -1;
    {
        let _a = Accum::new(0);
        unsafe { glGetIntegerv(GL_ACCUM_RED_BITS, &mut bits) };
        assert_eq!(bits, 0);
        glAccum(GL_ACCUM, 1.0);
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "no accumulation buffer");
        glClear(GL_ACCUM_BUFFER_BIT);
        assert_eq!(glGetError(), GL_NO_ERROR, "clearing an absent buffer is not an error");
    }
    let _a = Accum::new(16);
    for pname in [GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS] {
        unsafe { glGetIntegerv(pname, &mut bits) };
        assert_eq!(bits, 16);
    }
}

#[test]
fn averaging_frames_with_accum_and_return_matches_the_real_number_mean() {
    let a = Accum::new(16);
    // Seven frames of different colours; each adds 1/7 of itself.
    let frames: Vec<[f32; 4]> = (0..7).map(|k| [k as f32 / 6.0, 1.0 - k as f32 / 9.0, (k * k) as f32 / 40.0, 0.5 + k as f32 / 20.0]).collect();
    let q = |v: f32| (v.clamp(0.0, 1.0) as f64 * 255.0).round() / 255.0; // what the colour buffer holds
    for (k, c) in frames.iter().enumerate() {
        clear_to(*c);
        glAccum(if k == 0 { GL_LOAD } else { GL_ACCUM }, 1.0 / 7.0);
    }
    glAccum(GL_RETURN, 1.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let expected: Vec<u8> = (0..4).map(|ch| fixed(frames.iter().map(|c| q(c[ch]) * (1.0f32 / 7.0) as f64).sum())).collect();
    for (x, y) in [(0, 0), (W - 1, H - 1), (5, 3)] {
        assert_eq!(a.pixel(x, y).to_vec(), expected, "pixel ({x}, {y})");
    }
}

#[test]
fn load_add_mult_and_return_follow_section_4_2_4() {
    let a = Accum::new(16);
    clear_to([0.4, 0.2, 0.8, 1.0]);
    glAccum(GL_LOAD, 0.5); // 0.2, 0.1, 0.4, 0.5 (of the stored 8-bit values)
    glAccum(GL_ADD, 0.25); // + 0.25
    glAccum(GL_MULT, 2.0); // × 2
    glAccum(GL_RETURN, 1.0);
    let stored = [102.0 / 255.0, 51.0 / 255.0, 204.0 / 255.0, 1.0];
    // The buffer holds values in [−1, 1]: blue and alpha stop at 1.
    let acc = stored.map(|c: f64| ((c * 0.5 + 0.25) * 2.0).min(1.0));
    assert_eq!(a.pixel(3, 3), acc.map(fixed));
    // RETURN scales by its value and clamps to [0, 1].
    glAccum(GL_RETURN, 0.5);
    assert_eq!(a.pixel(3, 3), acc.map(|c| fixed(c * 0.5)));
    glAccum(GL_RETURN, 10.0);
    assert_eq!(a.pixel(3, 3), [255, 255, 255, 255]);
    glAccum(GL_RETURN, -1.0);
    assert_eq!(a.pixel(3, 3), [0, 0, 0, 0]);
    // Values stay within [−1, 1]: MULT by −4 then RETURN −1 gives 1, not 4.
    glAccum(GL_LOAD, 0.0);
    glAccum(GL_ADD, 0.5);
    glAccum(GL_MULT, -4.0);
    glAccum(GL_RETURN, -0.5);
    assert_eq!(a.pixel(0, 0), [128, 128, 128, 128], "−1 × −0.5 = 0.5");
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn return_honours_the_colour_mask_and_every_operation_the_scissor_box() {
    let a = Accum::new(16);
    glClearAccum(1.0, 1.0, 1.0, 1.0);
    glClear(GL_ACCUM_BUFFER_BIT);
    clear_to([0.0, 0.0, 0.0, 0.0]);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(a.pixel(0, 0), [255, 0, 255, 0]);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // Only the scissor box is loaded, cleared and returned.
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 2, 4, 4);
    glClearAccum(0.0, 0.0, 0.0, 0.0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(a.pixel(3, 3), [0, 0, 0, 0], "inside the box: cleared to 0");
    assert_eq!(a.pixel(0, 0), [255, 0, 255, 0], "outside the box: untouched");
    glDisable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1.0);
    assert_eq!(a.pixel(0, 0), [255, 255, 255, 255], "the accumulation buffer outside the box kept 1");
    assert_eq!(a.pixel(3, 3), [0, 0, 0, 0]);
}

#[test]
fn clear_accum_is_clamped_queried_and_saved_by_the_accum_buffer_bit() {
    let _a = Accum::new(16);
    let value = || {
        let mut v = [0f32; 4];
        unsafe { glGetFloatv(GL_ACCUM_CLEAR_VALUE, v.as_mut_ptr()) };
        v
    };
    assert_eq!(value(), [0.0; 4]);
    glClearAccum(-2.0, 0.25, f32::NAN, 3.0);
    assert_eq!(value(), [-1.0, 0.25, 0.0, 1.0]);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0.5, 0.5, 0.5, 0.5);
    glPopAttrib();
    assert_eq!(value(), [-1.0, 0.25, 0.0, 1.0]);
    let mut i = [0i32; 4];
    unsafe { glGetIntegerv(GL_ACCUM_CLEAR_VALUE, i.as_mut_ptr()) };
    // §6.1.2: c → ((2³² − 1)c − 1) / 2, like every colour.
    assert_eq!(i, [i32::MIN, 536870911, 0, i32::MAX]);
}

#[test]
fn accum_errors_and_display_lists() {
    let a = Accum::new(16);
    glAccum(GL_RENDER, 1.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glAccum(GL_LOAD, f32::NAN);
    assert_eq!(glGetError(), GL_NO_ERROR, "NaN counts as 0");
    // Compiled, the operations run when the list does.
    clear_to([1.0, 0.0, 0.0, 1.0]);
    glNewList(1, GL_COMPILE);
    glAccum(GL_LOAD, 0.5);
    glAccum(GL_RETURN, 1.0);
    glEndList();
    assert_eq!(a.pixel(1, 1), [255, 0, 0, 255]);
    glCallList(1);
    assert_eq!(a.pixel(1, 1), [128, 0, 0, 128]);
}
