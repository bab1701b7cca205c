//! Texturing end to end through the C ABI: texel placement, completeness,
//! texture matrices and coordinate generation (GL 1.5 §2.11.4, §3.8).

mod common;
use common::*;
use softgl::*;

/// A 2×2 RGBA texture: red, green / blue, white (rows bottom up), NEAREST.
fn checker() -> u32 {
    let texels: [u8; 16] = [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255];
    texture_2d(2, 2, &texels, GL_NEAREST, GL_REPLACE)
}

fn square(texcoords: bool) {
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)] {
        if texcoords {
            glTexCoord2f(x / 8.0, y / 8.0);
        }
        glVertex2f(x, y);
    }
    glEnd();
}

const RED: [u8; 4] = [255, 0, 0, 255];
const GREEN: [u8; 4] = [0, 255, 0, 255];
const BLUE: [u8; 4] = [0, 0, 255, 255];
const WHITE: [u8; 4] = [255, 255, 255, 255];

fn quadrants(o: &Offscreen) -> [[u8; 4]; 4] {
    [o.pixel(1, 1), o.pixel(6, 1), o.pixel(1, 6), o.pixel(6, 6)]
}

#[test]
fn nearest_texels_land_on_their_quadrants() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    checker();
    square(true);
    assert_eq!(quadrants(&o), [RED, GREEN, BLUE, WHITE]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn an_incomplete_texture_disables_its_unit() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    checker();
    // The default minification filter uses mipmaps, and only level 0 exists.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR as i32);
    glColor4ub(10, 20, 30, 255);
    square(true);
    assert_eq!(quadrants(&o), [[10, 20, 30, 255]; 4]);
}

#[test]
fn the_texture_matrix_transforms_texture_coordinates() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    checker();
    // s' = 1 − s mirrors the texture left to right.
    glMatrixMode(GL_TEXTURE);
    glTranslatef(1.0, 0.0, 0.0);
    glScalef(-1.0, 1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    square(true);
    assert_eq!(quadrants(&o), [GREEN, RED, WHITE, BLUE]);
}

#[test]
fn object_and_eye_linear_generation_equal_explicit_coordinates() {
    for mode in [GL_OBJECT_LINEAR, GL_EYE_LINEAR] {
        let o = Offscreen::new(8, 8);
        o.pixel_projection();
        checker();
        let (s, t) = ([0.125f32, 0.0, 0.0, 0.0], [0.0f32, 0.125, 0.0, 0.0]);
        let plane = if mode == GL_OBJECT_LINEAR { GL_OBJECT_PLANE } else { GL_EYE_PLANE };
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode as i32);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode as i32);
        unsafe {
            glTexGenfv(GL_S, plane, s.as_ptr());
            glTexGenfv(GL_T, plane, t.as_ptr());
        }
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        square(false);
        assert_eq!(quadrants(&o), [RED, GREEN, BLUE, WHITE], "mode {mode:#x}");
        assert_eq!(glGetError(), GL_NO_ERROR);
    }
}

#[test]
fn eye_planes_are_fixed_by_the_modelview_at_specification() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    checker();
    // An eye plane is stored as (p) M⁻¹ with M the modelview when it is
    // given (§2.11.4), here a translation by +8 in x.
    glPushMatrix();
    glTranslatef(8.0, 0.0, 0.0);
    let s = [0.125f32, 0.0, 0.0, 0.0];
    unsafe { glTexGenfv(GL_S, GL_EYE_PLANE, s.as_ptr()) };
    glPopMatrix();
    let mut back = [0.0f32; 4];
    unsafe { glGetTexGenfv(GL_S, GL_EYE_PLANE, back.as_mut_ptr()) };
    // (p) M⁻¹ with M a translation by +8 in x: p4' = p4 − 8·p1 = −1.
    assert_eq!(back, [0.125, 0.0, 0.0, -1.0]);
}

#[test]
fn sphere_map_gives_the_centre_for_a_normal_facing_the_viewer() {
    let o = Offscreen::new(8, 8);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    checker();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    // Eye direction at the vertex: u = (0, 0, −1); normal (0, 0, 1):
    // r = u − 2n(n·u) = (0, 0, 1), m = 2·√(0 + 0 + 4) = 4, s = t = 0.5.
    glNormal3f(0.0, 0.0, 1.0);
    glBegin(GL_POINTS);
    glVertex3f(0.0, 0.0, -1.0);
    glEnd();
    // s = t = 0.5 is the corner of the four texels: NEAREST takes texel (1, 1).
    assert_eq!(o.pixel(4, 4), WHITE);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut mode = 0;
    unsafe { glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &mut mode) };
    assert_eq!(mode as u32, GL_SPHERE_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM, "sphere maps generate s and t only");
}

#[test]
fn multitexture_units_apply_in_order_with_their_own_coordinates() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    glActiveTexture(GL_TEXTURE0);
    checker();
    glActiveTexture(GL_TEXTURE1);
    // Unit 1: a 1×1 grey texture modulating unit 0's result.
    let grey = [128u8, 128, 128, 255];
    let mut name = 0;
    unsafe { glGenTextures(1, &mut name) };
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    unsafe { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as i32, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, grey.as_ptr().cast()) };
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)] {
        glMultiTexCoord2f(GL_TEXTURE0, x / 8.0, y / 8.0);
        glMultiTexCoord2f(GL_TEXTURE1, 0.5, 0.5);
        glVertex2f(x, y);
    }
    glEnd();
    // 255 · 128/255 = 128 exactly; alpha 255 · 255/255.
    assert_eq!(quadrants(&o), [[128, 0, 0, 255], [0, 128, 0, 255], [0, 0, 128, 255], [128, 128, 128, 255]]);
}

/// A floor receding from the viewer, textured with a 64 × 64 pyramid whose
/// level k is one solid grey (40·k), NEAREST_MIPMAP_NEAREST, under the
/// given `GL_PERSPECTIVE_CORRECTION_HINT`: which level each pixel took.
fn levels_on_a_tilted_plane(hint: GLenum) -> Vec<Vec<u8>> {
    let o = Offscreen::new(64, 64);
    let mut name = 0;
    unsafe { glGenTextures(1, &mut name) };
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for level in 0..7 {
        let size = 64 >> level;
        let texels = vec![(40 * level) as u8; size * size];
        unsafe { glTexImage2D(GL_TEXTURE_2D, level as i32, GL_LUMINANCE as i32, size as i32, size as i32, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels.as_ptr().cast()) };
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, hint);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (s, t, x, z) in [(0.0, 0.0, -2.0, -1.0), (8.0, 0.0, 2.0, -1.0), (8.0, 64.0, 2.0, -40.0), (0.0, 64.0, -2.0, -40.0)] {
        glTexCoord2f(s, t);
        glVertex3f(x, -0.6, z);
    }
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
    (0..64).map(|y| (0..64).map(|x| o.pixel(x, y)[0] / 40).collect()).collect()
}

/// Aligned 2 × 2 quads of covered pixels whose pixels took different levels.
fn quads_with_two_levels(levels: &[Vec<u8>]) -> usize {
    let mut mixed = 0;
    for y in (0..64).step_by(2) {
        for x in (0..64).step_by(2) {
            let q = [levels[y][x], levels[y][x + 1], levels[y + 1][x], levels[y + 1][x + 1]];
            if q.iter().all(|&l| l > 0) && q.iter().any(|&l| l != q[0]) {
                mixed += 1;
            }
        }
    }
    mixed
}

#[test]
fn level_of_detail_is_one_per_pixel_quad_by_default_and_per_fragment_under_the_nicest_hint() {
    let quad = levels_on_a_tilted_plane(GL_DONT_CARE);
    let shown: std::collections::BTreeSet<u8> = quad.iter().flatten().copied().collect();
    assert!(shown.len() >= 4, "several levels on the plane: {shown:?}");
    assert_eq!(quads_with_two_levels(&quad), 0, "one level per 2 × 2 quad by default");
    assert_eq!(levels_on_a_tilted_plane(GL_FASTEST), quad);
    let exact = levels_on_a_tilted_plane(GL_NICEST);
    assert!(quads_with_two_levels(&exact) > 0, "per-fragment λ crosses level boundaries inside quads");
    let differing = quad.iter().flatten().zip(exact.iter().flatten()).filter(|(a, b)| a != b).count();
    assert!(differing > 0 && differing < 64 * 64 / 10, "the two forms differ only along level boundaries: {differing}");
}
