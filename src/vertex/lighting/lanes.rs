//! The lighting equation (GL 1.5 §2.14.1) for eight vertices at once: what
//! [`super::light_vertex`] computes for each, with the vertices in lanes,
//! so that their square roots, divisions and powers run side by side
//! rather than one vertex's chain of them after another's.
//!
//! Takes: the prepared [`Lighting`] of a run of vertices and a
//! [`LightBlock`] of up to [`LANES`] vertices (eye coordinates, eye-space
//! normals, current colours). Hands on: each vertex's [`LitColors`],
//! unclamped, as [`super::light_vertex`] gives them.
//!
//! Every lane runs the scalar equation's `f64` operations in its order
//! (glam's dot products, lengths and normalisations are written out as
//! glam forms them), and where the scalar form skips a term (a light
//! whose attenuation or spot factor is zero, a specular term with n·VP
//! zero) the lane keeps its sum unchanged: so each vertex's colours are
//! the same bits as [`super::light_vertex`]'s, which the tests check over
//! random lights, materials and vertices. Lanes past the block's length
//! compute on copies of its first vertex and are not handed on.

use glam::{DVec3, DVec4};

use super::{power_lanes, LightTerms, Lighting, LitColors};

/// Vertices a [`LightBlock`] holds: eight `f64` lanes are one AVX-512
/// register.
pub const LANES: usize = 8;

type Lanes = [f64; LANES];

/// The inputs of up to [`LANES`] vertices, component by component.
#[derive(Clone, Debug)]
pub struct LightBlock {
    len: usize,
    eye: [Lanes; 4],
    normal: [Lanes; 3],
    color: [Lanes; 4],
}

impl Default for LightBlock {
    fn default() -> Self {
        LightBlock { len: 0, eye: [[0.0; LANES]; 4], normal: [[0.0; LANES]; 3], color: [[0.0; LANES]; 4] }
    }
}

impl LightBlock {
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn is_full(&self) -> bool {
        self.len == LANES
    }

    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Adds a vertex: its eye coordinates, eye-space normal (as the scalar
    /// equation takes them) and current colour. Ignored when full.
    pub fn push(&mut self, eye: DVec4, normal: DVec3, color: [f32; 4]) {
        let i = self.len;
        if i >= LANES {
            return;
        }
        for (lanes, v) in self.eye.iter_mut().zip(eye.to_array()) {
            lanes[i] = v;
        }
        for (lanes, v) in self.normal.iter_mut().zip(normal.to_array()) {
            lanes[i] = v;
        }
        for (lanes, v) in self.color.iter_mut().zip(color) {
            lanes[i] = v as f64;
        }
        self.len = i + 1;
    }

    /// The lanes past the length filled with the first vertex's inputs:
    /// values the equation is defined on, whatever was there before.
    fn padded(&self) -> LightBlock {
        let mut b = self.clone();
        for lanes in b.eye.iter_mut().chain(b.normal.iter_mut()).chain(b.color.iter_mut()) {
            let first = lanes[0];
            for v in &mut lanes[self.len.max(1)..] {
                *v = first;
            }
        }
        b
    }
}

/// A function of the lane index, for every lane. (Written as loops, not
/// `array::map` or `from_fn`, which may stay calls of their own compiled
/// without the copy's target features.)
#[inline(always)]
fn lanes(f: impl Fn(usize) -> f64) -> Lanes {
    let mut out = [0.0; LANES];
    for (i, o) in out.iter_mut().enumerate() {
        *o = f(i);
    }
    out
}

/// A condition of the lane index, for every lane.
#[inline(always)]
fn mask(f: impl Fn(usize) -> bool) -> [bool; LANES] {
    let mut out = [false; LANES];
    for (i, o) in out.iter_mut().enumerate() {
        *o = f(i);
    }
    out
}

/// A three-vector per lane.
type Vec3Lanes = [Lanes; 3];

/// A function of the component and the lane index, for every component of
/// every lane.
#[inline(always)]
fn lanes3(f: impl Fn(usize, usize) -> f64) -> Vec3Lanes {
    let mut out = [[0.0; LANES]; 3];
    for (c, o) in out.iter_mut().enumerate() {
        *o = lanes(|i| f(c, i));
    }
    out
}

/// The same vector in every lane.
#[inline(always)]
fn splat3(v: DVec3) -> Vec3Lanes {
    let v = v.to_array();
    lanes3(|c, _| v[c])
}

/// glam's `DVec3::dot`: `(x·x') + (y·y') + (z·z')`.
#[inline(always)]
fn dot(a: &Vec3Lanes, b: &Vec3Lanes) -> Lanes {
    lanes(|i| (a[0][i] * b[0][i]) + (a[1][i] * b[1][i]) + (a[2][i] * b[2][i]))
}

/// glam's `DVec3::normalize_or_zero`: times `1 / √(v·v)` where that is
/// finite and positive, else zero.
#[inline(always)]
fn normalize_or_zero(v: &Vec3Lanes) -> Vec3Lanes {
    let squared = dot(v, v);
    let rcp = lanes(|i| 1.0 / squared[i].sqrt());
    let ok = mask(|i| rcp[i].is_finite() && rcp[i] > 0.0);
    lanes3(|c, i| if ok[i] { v[c][i] * rcp[i] } else { 0.0 })
}

/// `v` where `keep` holds, else `old`.
#[inline(always)]
fn select(keep: &[bool; LANES], v: &Lanes, old: &Lanes) -> Lanes {
    lanes(|i| if keep[i] { v[i] } else { old[i] })
}

/// The material of face `f` in lanes: emission, ambient, diffuse and
/// specular colours, each the material's or, where colour material
/// replaces it, the vertex's current colour.
#[inline(always)]
fn material_lanes(l: &Lighting, f: usize, color: &[Lanes; 4]) -> [[Lanes; 4]; 4] {
    let m = &l.material[f];
    let replaced = l.color_material_targets(f);
    let own = [m.emission, m.ambient, m.diffuse, m.specular];
    let mut out = [[[0.0; LANES]; 4]; 4];
    for (k, o) in out.iter_mut().enumerate() {
        for (ch, lanes) in o.iter_mut().enumerate() {
            *lanes = if replaced[k] { color[ch] } else { [own[k][ch] as f64; LANES] };
        }
    }
    out
}

crate::cpu::multiversioned! {
    /// [`super::light_vertex`] for each vertex of `block`, into
    /// `out[..block.len()]`.
    pub fn light_lanes(l: &Lighting, block: &LightBlock, out: &mut [LitColors; LANES]) {
        let b = block.padded();
        let faces = if l.two_side { 2 } else { 1 };
        for f in 0..faces {
            let [emission, ambient, diffuse, specular] = material_lanes(l, f, &b.color);
            let n = lanes3(|c, i| if f == 0 { b.normal[c][i] } else { -b.normal[c][i] });
            let material = MaterialLanes { emission: &emission, ambient: &ambient, diffuse: &diffuse, specular: &specular, shininess: l.material[f].shininess as f64 };
            let (mut c, mut spec) = face_lanes(l, &b.eye, &n, &material);
            let alpha = diffuse[3];
            if !l.separate {
                for k in 0..4 {
                    c[k] = lanes(|i| c[k][i] + spec[k][i]);
                }
            }
            c[3] = alpha;
            if !l.separate {
                spec = [[0.0; LANES]; 4];
            }
            for (i, o) in out.iter_mut().enumerate().take(block.len) {
                o.primary[f] = [c[0][i], c[1][i], c[2][i], c[3][i]];
                o.secondary[f] = [spec[0][i], spec[1][i], spec[2][i], spec[3][i]];
            }
        }
        if faces == 1 {
            for o in out.iter_mut().take(block.len) {
                o.primary[1] = o.primary[0];
                o.secondary[1] = o.secondary[0];
            }
        }
    }
}

/// One face's material in lanes ([`material_lanes`]) and its shininess.
struct MaterialLanes<'a> {
    emission: &'a [Lanes; 4],
    ambient: &'a [Lanes; 4],
    diffuse: &'a [Lanes; 4],
    specular: &'a [Lanes; 4],
    shininess: f64,
}

/// `Lighting::face_color` in lanes: the colour and specular sums of one
/// face, `n` pointing out of it.
#[inline(always)]
fn face_lanes(l: &Lighting, eye: &[Lanes; 4], n: &Vec3Lanes, m: &MaterialLanes) -> ([Lanes; 4], [Lanes; 4]) {
    let MaterialLanes { emission, ambient, diffuse, specular, shininess } = *m;
    let pv = if !l.reads_place { [[0.0; LANES]; 3] } else { lanes3(|c, i| if eye[3][i] != 0.0 { eye[c][i] / eye[3][i] } else { eye[c][i] }) };
    let ma = l.model_ambient.to_array();
    let mut c = [[0.0; LANES]; 4];
    for (k, ck) in c.iter_mut().enumerate() {
        *ck = lanes(|i| emission[k][i] + ambient[k][i] * ma[k]);
    }
    let mut spec = [[0.0; LANES]; 4];
    for t in &l.lights[..l.count] {
        let (vp, att) = to_light(t, &pv);
        let spot = match t.spot {
            None => [1.0; LANES],
            Some((sd, cos_cutoff, exponent)) => {
                let sd = sd.to_array();
                let cos = lanes(|i| (-vp[0][i] * sd[0]) + (-vp[1][i] * sd[1]) + (-vp[2][i] * sd[2]));
                let p = power_lanes(lanes(|i| cos[i].max(0.0)), exponent);
                lanes(|i| if cos[i] >= cos_cutoff { p[i] } else { 0.0 })
            }
        };
        let k = lanes(|i| att[i] * spot[i]);
        let lit = mask(|i| k[i] != 0.0);
        let nvp = dot(n, &vp);
        let ndotl = lanes(|i| nvp[i].max(0.0));
        let (la, ld, ls) = (t.ambient.to_array(), t.diffuse.to_array(), t.specular.to_array());
        for ch in 0..4 {
            let sum = lanes(|i| c[ch][i] + k[i] * (ambient[ch][i] * la[ch] + diffuse[ch][i] * ld[ch] * ndotl[i]));
            c[ch] = select(&lit, &sum, &c[ch]);
        }
        let shiny = mask(|i| lit[i] && ndotl[i] != 0.0);
        if !shiny.contains(&true) {
            continue;
        }
        let h = match t.half {
            Some(h) => splat3(h),
            None => {
                let to_eye = if l.local_viewer { normalize_or_zero(&lanes3(|c, i| -pv[c][i])) } else { splat3(DVec3::Z) };
                normalize_or_zero(&lanes3(|c, i| vp[c][i] + to_eye[c][i]))
            }
        };
        let nh = dot(n, &h);
        let s = power_lanes(lanes(|i| nh[i].max(0.0)), shininess);
        for ch in 0..4 {
            let sum = lanes(|i| spec[ch][i] + k[i] * s[i] * specular[ch][i] * ls[ch]);
            spec[ch] = select(&shiny, &sum, &spec[ch]);
        }
    }
    c[3] = diffuse[3];
    spec[3] = [0.0; LANES];
    (c, spec)
}

/// VP_pli, the unit vector from each vertex to light `t`, and the light's
/// attenuation there.
#[inline(always)]
fn to_light(t: &LightTerms, pv: &Vec3Lanes) -> (Vec3Lanes, Lanes) {
    match t.place {
        Some(place) => {
            let p = place.to_array();
            let d = lanes3(|c, i| p[c] - pv[c][i]);
            let squared = dot(&d, &d);
            let distance = lanes(|i| squared[i].sqrt());
            let [k0, k1, k2] = t.attenuation;
            let att = lanes(|i| {
                let a = k0 + k1 * distance[i] + k2 * distance[i] * distance[i];
                if a > 0.0 {
                    1.0 / a
                } else {
                    0.0
                }
            });
            (normalize_or_zero(&d), att)
        }
        None => (splat3(t.direction), [1.0; LANES]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::enums::*;
    use crate::state::lighting::LightingState;
    use proptest::prelude::*;

    /// A lighting state from the proptest's numbers: up to three lights of
    /// every kind, with and without colour material, two-sided lighting,
    /// local viewer and separate specular colour.
    fn state(seed: &[f32], flags: u32) -> LightingState {
        let mut s = LightingState::default();
        let mut at = 0;
        let mut next = || {
            at += 1;
            seed[at % seed.len()]
        };
        s.enabled = true;
        s.two_side = flags & 1 != 0;
        s.local_viewer = flags & 2 != 0;
        s.color_control = if flags & 4 != 0 { GL_SEPARATE_SPECULAR_COLOR } else { GL_SINGLE_COLOR };
        s.color_material = flags & 8 != 0;
        s.color_material_face = [GL_FRONT, GL_BACK, GL_FRONT_AND_BACK][(flags >> 4) as usize % 3];
        s.color_material_mode = [GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE][(flags >> 6) as usize % 5];
        s.model_ambient = [next().abs(), next().abs(), next().abs(), 1.0];
        for f in 0..2 {
            let m = &mut s.material[f];
            m.ambient = [next().abs(), next().abs(), next().abs(), next().abs()];
            m.diffuse = [next().abs(), next().abs(), next().abs(), next().abs()];
            m.specular = [next().abs(), next().abs(), next().abs(), 1.0];
            m.emission = [next().abs() * 0.1, 0.0, next().abs() * 0.1, 1.0];
            // Integral and fractional shininess, and none.
            m.shininess = [0.0, 24.0, 7.5, 128.0][((flags >> 9) as usize + f) % 4];
        }
        let lights = 1 + (flags >> 11) as usize % 3;
        for (k, light) in s.lights.iter_mut().enumerate().take(lights) {
            light.enabled = true;
            let positional = (flags >> (13 + k)) & 1 != 0;
            light.position = [next(), next(), next(), if positional { 0.5 + next().abs() } else { 0.0 }];
            light.ambient = [next().abs(), next().abs(), next().abs(), 1.0];
            light.diffuse = [next().abs(), next().abs(), next().abs(), 1.0];
            light.specular = [next().abs(), next().abs(), next().abs(), 1.0];
            light.attenuation = [1.0, next().abs(), next().abs()];
            if (flags >> (16 + k)) & 1 != 0 {
                light.spot_cutoff = 20.0 + 60.0 * next().abs().min(1.0);
                light.spot_direction = [next(), next(), -1.0];
                light.spot_exponent = [0.0, 3.0, 2.5][k % 3];
            }
        }
        s
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Every vertex of a block gets the bits `light_vertex` gives it,
        /// whatever the block's length.
        #[test]
        fn lanes_give_the_colours_of_light_vertex_bit_for_bit(
            seed in proptest::collection::vec(-1.0f32..1.0, 24..48),
            flags in 0u32..(1 << 19),
            vertices in proptest::collection::vec((proptest::array::uniform4(-2.0f64..2.0), proptest::array::uniform3(-1.0f64..1.0), proptest::array::uniform4(0.0f32..1.0)), 0..=LANES),
        ) {
            let l = Lighting::new(&state(&seed, flags));
            let mut block = LightBlock::default();
            for (e, n, c) in &vertices {
                // Some vertices with w = 0, and some normals of length zero.
                block.push(DVec4::from_array(*e), DVec3::from_array(*n).normalize_or_zero(), *c);
            }
            let mut out = [LitColors { primary: [[f64::NAN; 4]; 2], secondary: [[f64::NAN; 4]; 2] }; LANES];
            light_lanes(&l, &block, &mut out);
            for (i, (e, n, c)) in vertices.iter().enumerate() {
                let want = super::super::light_vertex(&l, DVec4::from_array(*e), DVec3::from_array(*n).normalize_or_zero(), *c);
                let bits = |x: &LitColors| [x.primary, x.secondary].map(|f| f.map(|c| c.map(f64::to_bits)));
                prop_assert_eq!(bits(&out[i]), bits(&want), "vertex {}", i);
            }
            // Nothing past the block's length is written.
            for o in &out[vertices.len()..] {
                prop_assert!(o.primary[0][0].is_nan());
            }
        }
    }
}
