//! `glCopyPixels` (GL 1.5 §4.3.3), stencil images in `glDrawPixels`, and
//! the pixel-transfer operations (§3.6.3, §3.6.5) in every command that
//! applies them: `glDrawPixels`, `glCopyPixels`, `glReadPixels`,
//! `glTexImage`, `glCopyTexImage` (and not `glGetTexImage`); the maps'
//! queries, conversions, attribute group and errors.

mod common;
use common::*;
use softgl::*;

fn read_rgba(x: i32, y: i32, w: i32, h: i32) -> Vec<u8> {
    let mut v = vec![0u8; (w * h * 4) as usize];
    unsafe { glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, v.as_mut_ptr().cast()) };
    v
}

fn read_one<T: Copy + Default>(x: i32, y: i32, format: GLenum, ty: GLenum) -> T {
    let mut v = T::default();
    unsafe { glReadPixels(x, y, 1, 1, format, ty, (&mut v as *mut T).cast()) };
    v
}

/// A distinct colour in every pixel of a `w × h` window.
fn paint_pattern(w: i32, h: i32) {
    let img: Vec<u8> = (0..w * h).flat_map(|i| [(i * 7 % 256) as u8, (i * 13 % 256) as u8, (i * 29 % 256) as u8, 255]).collect();
    glWindowPos2i(0, 0);
    unsafe { glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.as_ptr().cast()) };
}

#[test]
fn copy_pixels_copies_colour_and_reads_an_overlapping_source_before_writing() {
    let o = Offscreen::new(16, 16);
    o.pixel_projection();
    paint_pattern(16, 16);
    let before = read_rgba(0, 0, 16, 16);
    let row = |v: &[u8], x: i32, y: i32, w: i32| v[((y * 16 + x) * 4) as usize..((y * 16 + x + w) * 4) as usize].to_vec();
    // Copy a 6 × 5 block one pixel right and up: the source overlaps.
    glWindowPos2i(3, 4);
    glCopyPixels(2, 3, 6, 5, GL_COLOR);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let after = read_rgba(0, 0, 16, 16);
    for j in 0..5 {
        assert_eq!(row(&after, 3, 4 + j, 6), row(&before, 2, 3 + j, 6), "row {j}");
    }
    assert_eq!(row(&after, 0, 0, 16), row(&before, 0, 0, 16), "outside the destination nothing changes");
    // Zoomed by 2: each source pixel covers a 2 × 2 block.
    glPixelZoom(2.0, 2.0);
    glWindowPos2i(10, 10);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    let zoomed = read_rgba(10, 10, 4, 4);
    for (dx, dy) in [(0, 0), (1, 1), (3, 2), (2, 3)] {
        let got = &zoomed[((dy * 4 + dx) * 4) as usize..][..4];
        assert_eq!(got, &row(&after, dx / 2, dy / 2, 1)[..], "({dx}, {dy})");
    }
    // Source pixels outside the window make no fragments.
    glPixelZoom(1.0, 1.0);
    let keep = read_rgba(0, 12, 4, 4);
    glWindowPos2i(0, 12);
    glCopyPixels(-4, -4, 4, 4, GL_COLOR);
    assert_eq!(read_rgba(0, 12, 4, 4), keep);
}

#[test]
fn copied_fragments_are_blended_like_any_others() {
    let o = Offscreen::new(4, 1);
    o.pixel_projection();
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0, 0.0, 0.0, 0.5);
    glRectf(0.0, 0.0, 1.0, 1.0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glWindowPos2i(2, 0);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    assert_eq!(o.pixel(2, 0), [255, 0, 255, 255], "red + the blue already there");
}

#[test]
fn copy_pixels_depth_copies_depth_values_exactly_and_stencil_under_its_write_mask() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, -0.9);
    glVertex3f(4.0, 0.0, 0.3);
    glVertex3f(4.0, 4.0, 0.7);
    glVertex3f(0.0, 4.0, 0.1);
    glEnd();
    let depth = |x, y| read_one::<u32>(x, y, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);
    let src: Vec<u32> = (0..16).map(|k| depth(k % 4, k / 4)).collect();
    glWindowPos2i(4, 4);
    glCopyPixels(0, 0, 4, 4, GL_DEPTH);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let dst: Vec<u32> = (0..16).map(|k| depth(4 + k % 4, 4 + k / 4)).collect();
    assert_eq!(dst, src, "24-bit depth survives the copy bit for bit");

    // Stencil: values 5 at the bottom-left, copied under write mask 0x0F
    // onto a region holding 0xF0.
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0xF0, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glRectf(4.0, 0.0, 8.0, 4.0);
    glStencilFunc(GL_ALWAYS, 0x35, 0xFF);
    glRectf(0.0, 0.0, 2.0, 2.0);
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0x0F);
    glWindowPos2i(4, 0);
    glCopyPixels(0, 0, 2, 2, GL_STENCIL);
    let stencil = |x, y| read_one::<u8>(x, y, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE);
    assert_eq!(stencil(4, 0), 0xF5);
    assert_eq!(stencil(6, 0), 0xF0, "beyond the copied 2 × 2");
}

#[test]
fn draw_pixels_writes_stencil_indices_through_scissor_and_write_mask() {
    let _o = Offscreen::new(4, 2);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    let img: [u8; 8] = [1, 2, 3, 4, 0xFF, 0x80, 7, 9];
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 3, 2);
    glStencilMask(0x7F);
    glWindowPos2i(0, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    unsafe { glDrawPixels(4, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img.as_ptr().cast()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut got = [0u8; 8];
    unsafe { glReadPixels(0, 0, 4, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got.as_mut_ptr().cast()) };
    assert_eq!(got, [1, 2, 3, 0, 0x7F, 0, 7, 0]);
    // Index shift and offset apply to stencil images.
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    unsafe { glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img.as_ptr().cast()) };
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    assert_eq!(read_one::<u8>(0, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE), 5);
}

#[test]
fn scale_bias_and_colour_maps_apply_to_draw_pixels_and_read_pixels() {
    let o = Offscreen::new(2, 1);
    glWindowPos2i(0, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5);
    glPixelTransferf(GL_BLUE_BIAS, 0.25);
    let px: [u8; 8] = [200, 100, 0, 255, 255, 0, 255, 255];
    unsafe { glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    // 200/255 · 0.5 = 100/255; 0 + 0.25 → 64 (63.75); 255 + 0.25 clamps.
    assert_eq!(o.pixel(0, 0), [100, 100, 64, 255]);
    assert_eq!(o.pixel(1, 0), [128, 0, 255, 255]);
    // Reading applies them again (§4.3.2), and the byte-copy path steps aside.
    let back = read_rgba(0, 0, 1, 1);
    assert_eq!(back, vec![50, 100, 128, 255]);
    glPixelTransferf(GL_RED_SCALE, 1.0);
    glPixelTransferf(GL_BLUE_BIAS, 0.0);
    assert_eq!(read_rgba(0, 0, 1, 1), vec![100, 100, 64, 255]);
    // A G→G map inverting green, under GL_MAP_COLOR.
    let invert: Vec<f32> = (0..256).map(|i| 1.0 - i as f32 / 255.0).collect();
    unsafe { glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, invert.as_ptr()) };
    let id: Vec<f32> = (0..256).map(|i| i as f32 / 255.0).collect();
    for m in [GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A] {
        unsafe { glPixelMapfv(m, 256, id.as_ptr()) };
    }
    glPixelTransferi(GL_MAP_COLOR, 1);
    assert_eq!(read_rgba(0, 0, 1, 1), vec![100, 155, 64, 255]);
    glPixelTransferi(GL_MAP_COLOR, 0);
    // Depth scale and bias on a depth read.
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5);
    glPixelTransferf(GL_DEPTH_BIAS, 0.125);
    let d: f32 = read_one(0, 0, GL_DEPTH_COMPONENT, GL_FLOAT);
    assert!((d - 0.375).abs() < 1e-6, "{d}");
}

#[test]
fn colour_index_images_become_rgba_through_the_index_maps() {
    let o = Offscreen::new(4, 1);
    let to_r = [0.0f32, 1.0, 0.5, 0.25];
    let to_a = [1.0f32; 4];
    unsafe {
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, to_r.as_ptr());
        glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, to_a.as_ptr());
    }
    let idx: [u8; 4] = [0, 1, 2, 7];
    glWindowPos2i(0, 0);
    unsafe { glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx.as_ptr().cast()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    let reds: Vec<u8> = (0..4).map(|x| o.pixel(x, 0)[0]).collect();
    assert_eq!(reds, vec![0, 255, 128, 64], "7 masks to 3");
    assert_eq!(o.pixel(0, 0)[3], 255);
}

#[test]
fn texture_uploads_and_copies_apply_the_transfer_but_get_tex_image_does_not() {
    let o = Offscreen::new(2, 2);
    o.pixel_projection();
    let texel: [u8; 4] = [100, 50, 200, 255];
    glPixelTransferf(GL_GREEN_SCALE, 2.0);
    unsafe { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as GLint, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.as_ptr().cast()) };
    let mut got = [0u8; 4];
    unsafe { glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got.as_mut_ptr().cast()) };
    assert_eq!(got, [100, 100, 200, 255], "applied once, at upload");
    // glCopyTexImage: through the transfer once.
    glPixelTransferf(GL_GREEN_SCALE, 1.0);
    glClearColor(0.2, 0.4, 0.6, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelTransferf(GL_RED_BIAS, 0.5);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 1, 1, 0);
    unsafe { glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got.as_mut_ptr().cast()) };
    assert_eq!(got, [179, 102, 153, 255]);
}

#[test]
fn pixel_maps_convert_integers_and_report_their_sizes() {
    let _o = Offscreen::new(1, 1);
    let v = [0u32, u32::MAX, u32::MAX / 2 + 1, 7];
    unsafe { glPixelMapuiv(GL_PIXEL_MAP_I_TO_B, 4, v.as_ptr()) };
    unsafe { glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 4, v.as_ptr()) };
    let mut f = [0f32; 4];
    unsafe { glGetPixelMapfv(GL_PIXEL_MAP_I_TO_B, f.as_mut_ptr()) };
    assert_eq!(f[..2], [0.0, 1.0]);
    assert!((f[2] - 0.5).abs() < 1e-6);
    let mut us = [0u16; 4];
    unsafe { glGetPixelMapusv(GL_PIXEL_MAP_I_TO_B, us.as_mut_ptr()) };
    assert_eq!(us[..2], [0, 65535]);
    let mut ui = [0u32; 4];
    unsafe { glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, ui.as_mut_ptr()) };
    assert_eq!(ui[3], 7, "index maps hold integers as they are");
    let mut size = 0;
    unsafe { glGetIntegerv(GL_PIXEL_MAP_I_TO_B_SIZE, &mut size) };
    assert_eq!(size, 4);
    unsafe { glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &mut size) };
    assert_eq!(size, 1, "initially one entry");
    // Errors (§3.6.3).
    unsafe {
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, f.as_ptr());
        assert_eq!(glGetError(), GL_INVALID_VALUE, "not a power of two");
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 300, f.as_ptr());
        assert_eq!(glGetError(), GL_INVALID_VALUE, "beyond GL_MAX_PIXEL_MAP_TABLE");
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, f.as_ptr());
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glPixelMapfv(GL_RED_SCALE, 1, f.as_ptr());
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glGetPixelMapfv(GL_RED_SCALE, f.as_mut_ptr());
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, std::ptr::null());
        glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, std::ptr::null_mut());
        assert_eq!(glGetError(), GL_NO_ERROR, "NULL does nothing");
    }
}

#[test]
fn pixel_transfer_values_are_queried_saved_by_the_pixel_mode_bit_and_compiled() {
    let _o = Offscreen::new(1, 1);
    let float = |p| {
        let mut v = 0f32;
        unsafe { glGetFloatv(p, &mut v) };
        v
    };
    assert_eq!((float(GL_RED_SCALE), float(GL_DEPTH_BIAS), float(GL_INDEX_SHIFT)), (1.0, 0.0, 0.0));
    glPixelTransferf(GL_ALPHA_BIAS, 0.5);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glPixelTransferi(GL_MAP_STENCIL, 1);
    assert_eq!((float(GL_ALPHA_BIAS), float(GL_INDEX_OFFSET)), (0.5, 3.0));
    assert_eq!(glIsEnabled(GL_MAP_STENCIL), GL_FALSE, "not an enable");
    glGetError();
    let mut b = 0u8;
    unsafe { glGetBooleanv(GL_MAP_STENCIL, &mut b) };
    assert_eq!(b, GL_TRUE);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0);
    glPixelZoom(3.0, 3.0);
    glPopAttrib();
    assert_eq!((float(GL_ALPHA_BIAS), float(GL_ZOOM_X)), (0.5, 1.0));
    glNewList(1, GL_COMPILE);
    glPixelTransferf(GL_GREEN_SCALE, 4.0);
    glEndList();
    assert_eq!(float(GL_GREEN_SCALE), 1.0);
    glCallList(1);
    assert_eq!(float(GL_GREEN_SCALE), 4.0);
    glPixelTransferf(GL_POST_CONVOLUTION_RED_SCALE, 1.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM, "no imaging subset");
}

#[test]
fn copy_pixels_errors_follow_section_4_3_3() {
    let _o = Offscreen::with_format(OSMESA_RGBA, 0, 0, 2, 2);
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH);
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "no depth buffer");
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "no stencil buffer");
    glCopyPixels(-1_000_000_000, 0, i32::MAX, i32::MAX, GL_COLOR);
    assert_eq!(glGetError(), GL_NO_ERROR, "an absurd size copies the part inside the window, quickly");
    glBegin(GL_POINTS);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}
