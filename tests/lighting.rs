//! The lighting equation through the C ABI (GL 1.5 §2.14.1): single-vertex
//! renders against the equation evaluated independently in f64, for random
//! lights and materials; two-sided lighting; local viewer; spotlight cutoff.
//!
//! Bound: every channel within 1 step of the f64 value rounded once (the
//! library evaluates in f64 too, but normals and matrices pass through f32).

mod common;
use common::*;
use softgl::*;

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn color(&mut self) -> [f32; 4] {
        [self.f() as f32, self.f() as f32, self.f() as f32, self.f() as f32]
    }
}

#[derive(Clone, Copy)]
struct L {
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    position: [f32; 4],
    spot_dir: [f32; 3],
    spot_exp: f32,
    cutoff: f32,
    att: [f32; 3],
}

#[derive(Clone, Copy)]
struct M {
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    emission: [f32; 4],
    shininess: f32,
}

fn norm(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if l == 0.0 {
        v
    } else {
        [v[0] / l, v[1] / l, v[2] / l]
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// §2.14.1 with the modelview the identity: eye = object coordinates.
fn equation(lights: &[L], m: &M, scene: [f32; 4], p: [f64; 3], n: [f64; 3], local: bool) -> [u8; 4] {
    let mut c = [0.0f64; 3];
    for k in 0..3 {
        c[k] = m.emission[k] as f64 + m.ambient[k] as f64 * scene[k] as f64;
    }
    for l in lights {
        let lp = [l.position[0] as f64, l.position[1] as f64, l.position[2] as f64];
        let (vp, d) = if l.position[3] != 0.0 {
            let w = l.position[3] as f64;
            let v = [lp[0] / w - p[0], lp[1] / w - p[1], lp[2] / w - p[2]];
            (norm(v), dot(v, v).sqrt())
        } else {
            (norm(lp), 0.0)
        };
        let att = if l.position[3] != 0.0 { 1.0 / (l.att[0] as f64 + l.att[1] as f64 * d + l.att[2] as f64 * d * d) } else { 1.0 };
        let spot = if l.cutoff == 180.0 || l.position[3] == 0.0 {
            1.0
        } else {
            let s = norm(l.spot_dir.map(|x| x as f64));
            let cos = -dot(vp, s);
            if cos >= (l.cutoff as f64).to_radians().cos() {
                if l.spot_exp == 0.0 { 1.0 } else { cos.max(0.0).powf(l.spot_exp as f64) }
            } else {
                0.0
            }
        };
        let nl = dot(n, vp).max(0.0);
        let eye = if local { norm([-p[0], -p[1], -p[2]]) } else { [0.0, 0.0, 1.0] };
        let h = norm([vp[0] + eye[0], vp[1] + eye[1], vp[2] + eye[2]]);
        let f = if nl != 0.0 { 1.0 } else { 0.0 };
        let nh = dot(n, h).max(0.0);
        let sp = if m.shininess == 0.0 { 1.0 } else { nh.powf(m.shininess as f64) };
        for k in 0..3 {
            c[k] += att * spot
                * (m.ambient[k] as f64 * l.ambient[k] as f64
                    + nl * m.diffuse[k] as f64 * l.diffuse[k] as f64
                    + f * sp * m.specular[k] as f64 * l.specular[k] as f64);
        }
    }
    let q = |v: f64| (v.clamp(0.0, 1.0) * 255.0 + 0.5).floor() as u8;
    [q(c[0]), q(c[1]), q(c[2]), q(m.diffuse[3] as f64)]
}

/// A light at `position` with white diffuse colour and no ambient or
/// specular colour, spot or attenuation (the tests override what they use).
fn white_light_at(position: [f32; 4]) -> L {
    L {
        ambient: [0.0, 0.0, 0.0, 1.0],
        diffuse: [1.0; 4],
        specular: [0.0, 0.0, 0.0, 1.0],
        position,
        spot_dir: [0.0, 0.0, -1.0],
        spot_exp: 0.0,
        cutoff: 180.0,
        att: [1.0, 0.0, 0.0],
    }
}

fn set_light(i: u32, l: &L) {
    let li = GL_LIGHT0 + i;
    unsafe {
        glLightfv(li, GL_AMBIENT, l.ambient.as_ptr());
        glLightfv(li, GL_DIFFUSE, l.diffuse.as_ptr());
        glLightfv(li, GL_SPECULAR, l.specular.as_ptr());
        glLightfv(li, GL_POSITION, l.position.as_ptr());
        glLightfv(li, GL_SPOT_DIRECTION, l.spot_dir.as_ptr());
    }
    glLightf(li, GL_SPOT_EXPONENT, l.spot_exp);
    glLightf(li, GL_SPOT_CUTOFF, l.cutoff);
    glLightf(li, GL_CONSTANT_ATTENUATION, l.att[0]);
    glLightf(li, GL_LINEAR_ATTENUATION, l.att[1]);
    glLightf(li, GL_QUADRATIC_ATTENUATION, l.att[2]);
    glEnable(li);
}

fn set_material(face: GLenum, m: &M) {
    unsafe {
        glMaterialfv(face, GL_AMBIENT, m.ambient.as_ptr());
        glMaterialfv(face, GL_DIFFUSE, m.diffuse.as_ptr());
        glMaterialfv(face, GL_SPECULAR, m.specular.as_ptr());
        glMaterialfv(face, GL_EMISSION, m.emission.as_ptr());
    }
    glMaterialf(face, GL_SHININESS, m.shininess);
}

/// Orthographic view of [−1, 1]³ onto 8×8 pixels; the vertex at `p` (z
/// inside the volume) lands on pixel (4, 4) when x = y = 0.
fn view(o: &Offscreen) {
    let _ = o;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

fn lit_point(o: &Offscreen, p: [f32; 3], n: [f32; 3]) -> [u8; 4] {
    glClear(GL_COLOR_BUFFER_BIT);
    glNormal3f(n[0], n[1], n[2]);
    glBegin(GL_POINTS);
    glVertex3f(p[0], p[1], p[2]);
    glEnd();
    o.pixel(4, 4)
}

#[test]
fn random_lights_and_materials_match_the_equation_within_one_step() {
    let o = Offscreen::new(8, 8);
    view(&o);
    glEnable(GL_LIGHTING);
    let mut rng = Rng(0xfeed_beef_1234_5678);
    let (mut worst, mut exact, mut cases) = (0i32, 0, 0);
    for round in 0..400 {
        let nlights = 1 + round % 3;
        let lights: Vec<L> = (0..nlights)
            .map(|_| {
                let positional = rng.f() < 0.6;
                let spot = positional && rng.f() < 0.5;
                L {
                    ambient: rng.color().map(|c| c * 0.3),
                    diffuse: rng.color(),
                    specular: rng.color(),
                    position: [
                        (rng.f() * 4.0 - 2.0) as f32,
                        (rng.f() * 4.0 - 2.0) as f32,
                        (rng.f() * 3.0 + 0.5) as f32,
                        if positional { 1.0 } else { 0.0 },
                    ],
                    spot_dir: [(rng.f() - 0.5) as f32, (rng.f() - 0.5) as f32, -1.0],
                    spot_exp: if spot { (rng.f() * 20.0) as f32 } else { 0.0 },
                    cutoff: if spot { (10.0 + rng.f() * 70.0) as f32 } else { 180.0 },
                    att: [1.0, (rng.f() * 0.3) as f32, (rng.f() * 0.1) as f32],
                }
            })
            .collect();
        let m = M {
            ambient: rng.color(),
            diffuse: rng.color(),
            specular: rng.color(),
            emission: rng.color().map(|c| c * 0.2),
            shininess: (rng.f() * 128.0) as f32,
        };
        let scene = rng.color().map(|c| c * 0.3);
        let local = round % 2 == 1;
        for i in 0..8 {
            glDisable(GL_LIGHT0 + i);
        }
        for (i, l) in lights.iter().enumerate() {
            set_light(i as u32, l);
        }
        set_material(GL_FRONT_AND_BACK, &m);
        unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene.as_ptr()) };
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local as i32);
        let n = norm([(rng.f() - 0.5) * 1.2, (rng.f() - 0.5) * 1.2, 1.0]);
        let p = [0.0, 0.0, (rng.f() * 2.0 - 1.0) * 0.9];
        let got = lit_point(&o, [0.0, 0.0, p[2] as f32], n.map(|x| x as f32));
        let want = equation(&lights, &m, scene, p, n.map(|x| x as f32 as f64), local);
        let d = (0..4).map(|k| (got[k] as i32 - want[k] as i32).abs()).max().unwrap();
        assert!(d <= 1, "round {round}: {got:?} vs the equation's {want:?}");
        worst = worst.max(d);
        exact += (d == 0) as i32;
        cases += 1;
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    println!("lighting: {exact} of {cases} exact, largest difference {worst} step(s)");
}

#[test]
fn two_sided_lighting_lights_back_faces_with_the_back_material_and_reversed_normal() {
    let o = Offscreen::new(8, 8);
    view(&o);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let front = M { ambient: [0.0; 4], diffuse: [1.0, 0.0, 0.0, 1.0], specular: [0.0, 0.0, 0.0, 1.0], emission: [0.0, 0.0, 0.0, 1.0], shininess: 0.0 };
    let back = M { diffuse: [0.0, 0.0, 1.0, 1.0], ..front };
    set_material(GL_FRONT, &front);
    set_material(GL_BACK, &back);
    let scene = [0.0f32, 0.0, 0.0, 1.0];
    unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene.as_ptr()) };
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    // Light from the viewer (directional +z); a clockwise (back-facing)
    // square whose normal points away from the light: the back face, lit
    // with the negated normal, is fully lit in the back material's blue.
    glNormal3f(0.0, 0.0, -1.0);
    glBegin(GL_QUADS);
    glVertex2f(-1.0, -1.0);
    glVertex2f(-1.0, 1.0);
    glVertex2f(1.0, 1.0);
    glVertex2f(1.0, -1.0);
    glEnd();
    assert_eq!(o.pixel(4, 4), [0, 0, 255, 255]);
    // One-sided: the same square takes the front colour, unlit (n·L < 0).
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glVertex2f(-1.0, -1.0);
    glVertex2f(-1.0, 1.0);
    glVertex2f(1.0, 1.0);
    glVertex2f(1.0, -1.0);
    glEnd();
    assert_eq!(o.pixel(4, 4), [0, 0, 0, 255]);
}

#[test]
fn spotlight_cutoff_separates_lit_and_unlit_vertices() {
    let o = Offscreen::new(8, 8);
    view(&o);
    glEnable(GL_LIGHTING);
    let l = L { cutoff: 30.0, ..white_light_at([0.0, 0.0, 5.0, 1.0]) };
    set_light(0, &l);
    let m = M { ambient: [0.0; 4], diffuse: [1.0, 1.0, 1.0, 1.0], specular: [0.0; 4], emission: [0.0, 0.0, 0.0, 1.0], shininess: 0.0 };
    set_material(GL_FRONT_AND_BACK, &m);
    let black = [0.0f32, 0.0, 0.0, 1.0];
    unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black.as_ptr()) };
    // The light sits at eye (x, 0, 5) pointing down −z; the vertex, at
    // object x translated by −x, is at the eye origin, so it is atan(x/5)
    // off the spot axis: 29° (inside the 30° cone) and 31° (outside).
    for (deg, lit) in [(29.0f64, true), (31.0, false)] {
        let x = 5.0 * deg.to_radians().tan();
        glLoadIdentity();
        unsafe { glLightfv(GL_LIGHT0, GL_POSITION, [x as f32, 0.0, 5.0, 1.0].as_ptr()) };
        glTranslatef(-x as f32, 0.0, 0.0);
        let got = lit_point(&o, [x as f32, 0.0, 0.0], [0.0, 0.0, 1.0]);
        if lit {
            assert!(got[0] > 200, "{deg}°: {got:?}");
        } else {
            assert_eq!(got, [0, 0, 0, 255], "{deg}°");
        }
    }
}

#[test]
fn light_model_and_colour_material_state_round_trips_through_glget() {
    let _o = Offscreen::new(4, 4);
    let mut v = [0i32; 4];
    unsafe { glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, v.as_mut_ptr()) };
    assert_eq!(v[0] as u32, GL_SINGLE_COLOR);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as i32);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    let mut b = [0u8; 1];
    unsafe {
        glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, v.as_mut_ptr());
        assert_eq!(v[0] as u32, GL_SEPARATE_SPECULAR_COLOR);
        glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, b.as_mut_ptr());
        assert_eq!(b[0], 1);
        glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, v.as_mut_ptr());
        assert_eq!(v[0] as u32, GL_DIFFUSE);
        let mut f = [0.0f32; 4];
        glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f.as_mut_ptr());
        assert_eq!(f, [0.2, 0.2, 0.2, 1.0]);
    }
    // Colour material tracks the current colour into the material.
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.25, 0.5, 0.75, 1.0);
    let mut d = [0.0f32; 4];
    unsafe { glGetMaterialfv(GL_FRONT, GL_DIFFUSE, d.as_mut_ptr()) };
    assert_eq!(d, [0.25, 0.5, 0.75, 1.0]);
    unsafe { glGetMaterialfv(GL_BACK, GL_DIFFUSE, d.as_mut_ptr()) };
    assert_eq!(d, [0.8, 0.8, 0.8, 1.0], "the back face is not tracked");
    glMaterialf(GL_FRONT, GL_SHININESS, 200.0);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_RGBA as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

/// glMaterial between glBegin and glEnd (§2.14.3 allows it) lights the
/// block's later vertices with the new material and the earlier ones with
/// the old, drawn at once and from a display list: the block's prepared
/// lighting is prepared again after it.
#[test]
fn a_material_change_inside_a_block_lights_only_the_vertices_after_it() {
    let o = Offscreen::new(8, 8);
    view(&o);
    glEnable(GL_LIGHTING);
    for i in 1..8 {
        glDisable(GL_LIGHT0 + i);
    }
    let light = L {
        ambient: [0.1, 0.1, 0.1, 1.0],
        diffuse: [0.9, 0.8, 0.7, 1.0],
        specular: [0.5, 0.5, 0.5, 1.0],
        att: [1.0, 0.1, 0.0],
        ..white_light_at([0.3, 0.4, 2.0, 1.0])
    };
    set_light(0, &light);
    let scene = [0.2f32, 0.2, 0.2, 1.0];
    unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene.as_ptr()) };
    let first = M { ambient: [0.2, 0.1, 0.0, 1.0], diffuse: [0.8, 0.1, 0.1, 1.0], specular: [0.3, 0.3, 0.3, 1.0], emission: [0.0; 4], shininess: 10.0 };
    let second = M { ambient: [0.0, 0.1, 0.2, 1.0], diffuse: [0.1, 0.2, 0.9, 0.5], specular: [0.0, 0.6, 0.0, 1.0], emission: [0.05, 0.0, 0.0, 1.0], shininess: 40.0 };
    let n = norm([0.2, -0.1, 1.0]);
    glNormal3f(n[0] as f32, n[1] as f32, n[2] as f32);
    let n = n.map(|x| x as f32 as f64);
    // Pixels (2, 4) and (6, 4): x = −0.5 and 0.5.
    let points = |o: &Offscreen| {
        set_material(GL_FRONT_AND_BACK, &first);
        glBegin(GL_POINTS);
        glVertex3f(-0.5, 0.0, 0.25);
        set_material(GL_FRONT_AND_BACK, &second);
        glVertex3f(0.5, 0.0, 0.25);
        glEnd();
        let _ = o;
    };
    let want = [
        equation(&[light], &first, scene, [-0.5, 0.0, 0.25], n, false),
        equation(&[light], &second, scene, [0.5, 0.0, 0.25], n, false),
    ];
    let close = |got: [u8; 4], want: [u8; 4]| (0..4).all(|k| (got[k] as i32 - want[k] as i32).abs() <= 1);
    glClear(GL_COLOR_BUFFER_BIT);
    points(&o);
    let got = [o.pixel(2, 4), o.pixel(6, 4)];
    assert!(close(got[0], want[0]) && close(got[1], want[1]), "drawn at once: {got:?} vs the equation's {want:?}");
    assert_ne!(want[0], want[1]);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    points(&o);
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    assert_eq!([o.pixel(2, 4), o.pixel(6, 4)], got, "from a display list");
    glDeleteLists(list, 1);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// Lighting, normalisation and colour material on, with three lights: a
/// directional one, a positional one with attenuation and a spotlight,
/// each with a specular colour, and a specular material.
fn three_lights() {
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    let lights = [
        L { specular: [0.7, 0.7, 0.7, 1.0], ..white_light_at([0.3, 0.5, 1.0, 0.0]) },
        L { att: [1.0, 0.01, 0.0005], diffuse: [0.9, 0.6, 0.3, 1.0], specular: [0.9, 0.6, 0.3, 1.0], ..white_light_at([60.0, 40.0, 50.0, 1.0]) },
        L { spot_dir: [0.3, -0.4, -1.0], spot_exp: 3.0, cutoff: 35.0, specular: [0.5, 0.5, 0.8, 1.0], ..white_light_at([25.0, 70.0, 40.0, 1.0]) },
    ];
    for (i, l) in lights.iter().enumerate() {
        set_light(i as u32, l);
    }
    unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.6f32, 0.6, 0.5, 1.0].as_ptr()) };
}

/// An `n` × `n` grid of vertices placed by `place(i, j)`, each with a
/// random colour and a random normal facing the viewer more or less
/// (unnormalised): positions, RGBA colours and normals as flat arrays.
fn grid(n: usize, seed: u64, place: impl Fn(usize, usize, &mut Rng) -> [f32; 3]) -> (Vec<f32>, Vec<f32>, Vec<f32>) {
    let mut rng = Rng(seed);
    let (mut xyz, mut rgba, mut nrm) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..n {
        for i in 0..n {
            xyz.extend(place(i, j, &mut rng));
            rgba.extend(rng.color());
            nrm.extend([rng.f() as f32 - 0.5, rng.f() as f32 - 0.5, 0.2 + rng.f() as f32]);
        }
    }
    (xyz, rgba, nrm)
}

/// Runs `draw` with vertex, colour (`f32` RGBA) and normal arrays enabled
/// over `xyz`, `rgba` and `nrm`, and disables them after.
fn draw_from_arrays(xyz: &[f32], rgba: &[f32], nrm: &[f32], draw: impl FnOnce()) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
    glColorPointer(4, GL_FLOAT, 0, rgba.as_ptr().cast());
    glNormalPointer(GL_FLOAT, 0, nrm.as_ptr().cast());
    draw();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
}

/// A lit grid drawn from arrays (its vertices lit eight at a time, over
/// several chunks and from the vertex cache, the grid's 2,025 vertices no
/// multiple of eight) gives the bytes of the same triangles sent one
/// vertex at a time between glBegin and glEnd under colour material: a
/// directional light, a positional one with attenuation and a spotlight,
/// two-sided lighting (every other row of triangles wound backwards), a
/// local viewer and the separate specular colour, with integral and
/// fractional exponents.
#[test]
fn lit_triangles_give_the_same_bytes_from_arrays_and_from_glbegin_glend() {
    const N: usize = 45;
    let o = Offscreen::new(96, 96);
    o.pixel_projection();
    let (xyz, rgba, nrm) = grid(N, 0x5eed_1234_abcd, |i, j, _| [i as f32 * 2.2, j as f32 * 2.2, ((i * 7 + j * 3) % 11) as f32 * 0.05 - 0.25]);
    let mut indices: Vec<u32> = Vec::new();
    for j in 0..N - 1 {
        for i in 0..N - 1 {
            let k = (j * N + i) as u32;
            let (a, b, c, d) = (k, k + 1, k + N as u32 + 1, k + N as u32);
            if j % 2 == 0 {
                indices.extend([a, b, c, a, c, d]);
            } else {
                indices.extend([a, c, b, a, d, c]);
            }
        }
    }
    three_lights();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE as GLint);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as GLint);
    let arrays = || {
        glClear(GL_COLOR_BUFFER_BIT);
        draw_from_arrays(&xyz, &rgba, &nrm, || unsafe { glDrawElements(GL_TRIANGLES, indices.len() as GLsizei, GL_UNSIGNED_INT, indices.as_ptr().cast()) });
        glFinish();
        o.buf.clone()
    };
    let one_by_one = || {
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for &k in &indices {
            let k = k as usize;
            unsafe {
                glColor4fv(rgba[4 * k..].as_ptr());
                glNormal3fv(nrm[3 * k..].as_ptr());
                glVertex3fv(xyz[3 * k..].as_ptr());
            }
        }
        glEnd();
        glFinish();
        o.buf.clone()
    };
    for (shininess, spot_exp) in [(20.0, 3.0), (7.5, 2.5)] {
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
        glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, spot_exp);
        let (blocks, single) = (arrays(), one_by_one());
        assert_eq!(glGetError(), GL_NO_ERROR);
        let covered = blocks.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count();
        let distinct: std::collections::HashSet<&[u8]> = blocks.chunks(4).collect();
        assert!(covered > 90 * 90 && distinct.len() > 1000, "the grid covers the canvas in many colours ({covered} pixels, {} colours)", distinct.len());
        assert!(blocks == single, "shininess {shininess}: arrays differ from glBegin/glEnd at {} pixels", blocks.chunks(4).zip(single.chunks(4)).filter(|(a, b)| a != b).count());
    }
}

/// Lit points drawn from arrays, 2,025 of them (lit eight at a time, the
/// last block short), each take the colour glRasterPos gives the same
/// vertex, which is lit by itself with the per-vertex equation: the same
/// lights as above, one-sided, with a local viewer.
#[test]
fn lit_points_from_arrays_take_the_colour_glrasterpos_lights_the_same_vertex_with() {
    const N: usize = 45;
    let o = Offscreen::new(96, 96);
    o.pixel_projection();
    let (xyz, rgba, nrm) = grid(N, 0x0dd_ba11, |i, j, rng| [i as f32 * 2.0 + 0.5, j as f32 * 2.0 + 0.5, rng.f() as f32 - 0.5]);
    three_lights();
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE as GLint);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_from_arrays(&xyz, &rgba, &nrm, || glDrawArrays(GL_POINTS, 0, (N * N) as GLsizei));
    let mut wrong = Vec::new();
    let mut distinct = std::collections::HashSet::new();
    for k in 0..N * N {
        unsafe {
            glColor4fv(rgba[4 * k..].as_ptr());
            glNormal3fv(nrm[3 * k..].as_ptr());
            glRasterPos3fv(xyz[3 * k..].as_ptr());
        }
        let mut c = [0.0f32; 4];
        unsafe { glGetFloatv(GL_CURRENT_RASTER_COLOR, c.as_mut_ptr()) };
        let want = c.map(|v| (v * 255.0).round() as u8);
        let got = o.pixel(2 * (k % N) as i32, 2 * (k / N) as i32);
        distinct.insert(got);
        if got != want {
            wrong.push((k, got, want));
        }
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(distinct.len() > 1000, "the points take many colours ({})", distinct.len());
    assert!(wrong.is_empty(), "{} of {} points differ from their raster colour, the first {:?}", wrong.len(), N * N, &wrong[..wrong.len().min(4)]);
}
