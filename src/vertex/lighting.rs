//! The lighting equation (GL 1.5 §2.14.1): per-vertex colours from the
//! lights, the material and the light model, for the front face and, with
//! two-sided lighting, the back face; with `GL_SEPARATE_SPECULAR_COLOR` the
//! specular term goes to the secondary colour (§2.14.1, GL 1.2).
//!
//! Takes: the lighting state prepared for a run of vertices ([`Lighting`]:
//! what does not depend on the vertex, computed once), then per vertex its
//! eye coordinates, its eye-space normal and the current colour (for
//! `GL_COLOR_MATERIAL`, §2.14.3). Hands on: unclamped colours;
//! the vertex stage clamps and converts them (§2.14.6, §2.14.9). Evaluated
//! in `f64`; [`lanes`] evaluates the same equation for eight vertices at
//! once, to the same bits.

use glam::{DVec3, DVec4};

use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::lighting::{Light, LightingState, Material, MAX_LIGHTS};

mod lanes;
pub use lanes::{light_lanes, LightBlock, LANES};

/// The lit colours of one vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitColors {
    /// `[front, back]` primary colours.
    pub primary: [[f64; 4]; 2],
    /// `[front, back]` secondary colours (the specular term with separate
    /// specular colour; zero otherwise).
    pub secondary: [[f64; 4]; 2],
}

fn v4(c: [f32; 4]) -> DVec4 {
    DVec4::new(c[0] as f64, c[1] as f64, c[2] as f64, c[3] as f64)
}

/// What an enabled light gives the lighting equation that does not depend
/// on the vertex: computed once for a run of vertices ([`Lighting::new`])
/// by the operations [`Lighting::face_color`] would otherwise repeat per vertex, so
/// the colours are the same bits.
#[derive(Clone, Copy, Debug, Default)]
struct LightTerms {
    /// A positional light's place P_pli with its w divided out; `None` for
    /// a directional light.
    place: Option<DVec3>,
    /// A directional light's VP_pli, the unit vector towards it.
    direction: DVec3,
    /// A directional light's half vector h_i for a viewer at infinity
    /// (`GL_LIGHT_MODEL_LOCAL_VIEWER` false): constant too.
    half: Option<DVec3>,
    /// k₀, k₁, k₂ (read for a positional light only).
    attenuation: [f64; 3],
    /// A positional light with a cutoff below 180°: its unit spot
    /// direction s_dli, the cosine of the cutoff and the spot exponent.
    spot: Option<(DVec3, f64, f64)>,
    ambient: DVec4,
    diffuse: DVec4,
    specular: DVec4,
}

impl LightTerms {
    fn new(light: &Light, local_viewer: bool) -> Self {
        let p = v4(light.position);
        let positional = p.w != 0.0;
        let direction = if positional { DVec3::ZERO } else { p.truncate().normalize_or_zero() };
        let spot = (positional && light.spot_cutoff != 180.0).then(|| {
            let sd = DVec3::new(light.spot_direction[0] as f64, light.spot_direction[1] as f64, light.spot_direction[2] as f64)
                .normalize_or_zero();
            (sd, (light.spot_cutoff as f64).to_radians().cos(), light.spot_exponent as f64)
        });
        LightTerms {
            place: positional.then(|| p.truncate() / p.w),
            direction,
            half: (!positional && !local_viewer).then(|| (direction + DVec3::Z).normalize_or_zero()),
            attenuation: light.attenuation.map(|k| k as f64),
            spot,
            ambient: v4(light.ambient),
            diffuse: v4(light.diffuse),
            specular: v4(light.specular),
        }
    }
}

/// The lighting state prepared for a run of vertices during which it
/// cannot change (an array draw, a display list's run of vertex commands,
/// a `glBegin`/`glEnd` block up to a `glMaterial` inside it): the enabled
/// lights' constant terms and what the equation reads of the rest.
#[derive(Clone, Debug)]
pub struct Lighting {
    pub enabled: bool,
    pub two_side: bool,
    lights: [LightTerms; MAX_LIGHTS],
    count: usize,
    material: [Material; 2],
    model_ambient: DVec4,
    local_viewer: bool,
    separate: bool,
    /// `GL_COLOR_MATERIAL`'s face and mode, when enabled.
    color_material: Option<(GLenum, GLenum)>,
    /// A positional light or the local viewer reads the vertex's place.
    reads_place: bool,
}

impl Lighting {
    pub fn new(l: &LightingState) -> Self {
        let mut lights = [LightTerms::default(); MAX_LIGHTS];
        let mut count = 0;
        if l.enabled {
            for light in l.lights.iter().filter(|li| li.enabled).take(MAX_LIGHTS) {
                lights[count] = LightTerms::new(light, l.local_viewer);
                count += 1;
            }
        }
        let reads_place = l.local_viewer || lights[..count].iter().any(|t| t.place.is_some());
        Lighting {
            enabled: l.enabled,
            two_side: l.two_side,
            lights,
            count,
            material: l.material,
            model_ambient: v4(l.model_ambient),
            local_viewer: l.local_viewer,
            separate: l.color_control == GL_SEPARATE_SPECULAR_COLOR,
            color_material: l.color_material.then_some((l.color_material_face, l.color_material_mode)),
            reads_place,
        }
    }

    /// Which of face `f`'s emission, ambient, diffuse and specular colours
    /// colour material replaces with the current colour (§2.14.3).
    fn color_material_targets(&self, f: usize) -> [bool; 4] {
        let Some((face, mode)) = self.color_material else { return [false; 4] };
        let applies = match face {
            GL_FRONT => f == 0,
            GL_BACK => f == 1,
            _ => true,
        };
        match mode {
            _ if !applies => [false; 4],
            GL_EMISSION => [true, false, false, false],
            GL_AMBIENT => [false, true, false, false],
            GL_DIFFUSE => [false, false, true, false],
            GL_SPECULAR => [false, false, false, true],
            _ => [false, true, true, false],
        }
    }

    /// The material of face `f` with colour material applied (§2.14.3).
    fn material(&self, f: usize, color: [f32; 4]) -> Material {
        let mut m = self.material[f];
        let [emission, ambient, diffuse, specular] = self.color_material_targets(f);
        for (replaced, c) in [(emission, &mut m.emission), (ambient, &mut m.ambient), (diffuse, &mut m.diffuse), (specular, &mut m.specular)] {
            if replaced {
                *c = color;
            }
        }
        m
    }

    /// The colour of one face (§2.14.1): `n` already points out of that face.
    fn face_color(&self, m: &Material, eye: DVec4, n: DVec3) -> (DVec4, DVec4) {
        // The vertex position, with w divided out (read only where a light
        // or the viewer is local).
        let pv = if !self.reads_place {
            DVec3::ZERO
        } else if eye.w != 0.0 {
            eye.truncate() / eye.w
        } else {
            eye.truncate()
        };
        let mut c = v4(m.emission) + v4(m.ambient) * self.model_ambient;
        let mut spec = DVec4::ZERO;
        for t in &self.lights[..self.count] {
            // VP_pli: the unit vector from the vertex to the light.
            let (vp, att) = match t.place {
                Some(place) => {
                    let d = place - pv;
                    let distance = d.length();
                    let [k0, k1, k2] = t.attenuation;
                    let a = k0 + k1 * distance + k2 * distance * distance;
                    (d.normalize_or_zero(), if a > 0.0 { 1.0 / a } else { 0.0 })
                }
                None => (t.direction, 1.0),
            };
            let spot = match t.spot {
                None => 1.0,
                Some((sd, cos_cutoff, exponent)) => {
                    let cos = (-vp).dot(sd);
                    if cos >= cos_cutoff {
                        power(cos.max(0.0), exponent)
                    } else {
                        0.0
                    }
                }
            };
            let k = att * spot;
            if k == 0.0 {
                continue;
            }
            let ndotl = n.dot(vp).max(0.0);
            let ambient = v4(m.ambient) * t.ambient;
            let diffuse = v4(m.diffuse) * t.diffuse * ndotl;
            c += k * (ambient + diffuse);
            if ndotl != 0.0 {
                let h = t.half.unwrap_or_else(|| {
                    let to_eye = if self.local_viewer { (-pv).normalize_or_zero() } else { DVec3::Z };
                    (vp + to_eye).normalize_or_zero()
                });
                let s = power(n.dot(h).max(0.0), m.shininess as f64);
                spec += k * s * v4(m.specular) * t.specular;
            }
        }
        // The colour's alpha is the diffuse material's (§2.14.1).
        c.w = m.diffuse[3] as f64;
        spec.w = 0.0;
        (c, spec)
    }
}

/// `x^y` with the conventions of the lighting equation: 0⁰ = 1.
fn power(x: f64, y: f64) -> f64 {
    power_lanes([x], y)[0]
}

/// [`power`] of each of `x`, one exponent for all (a material's shininess
/// or a light's spot exponent, which lie in [0, 128], §2.14.2). An
/// integral exponent is taken by repeated squaring, the same products in
/// every lane whatever their number, so that a vertex's colours do not
/// depend on how many are lit together; its relative error is below
/// 2⁸ ulp (2⁻⁴⁴; `powf`'s is below one ulp), some 2³⁶ times finer than an
/// 8-bit step. Other exponents take `powf` lane by lane.
#[inline(always)]
fn power_lanes<const N: usize>(x: [f64; N], y: f64) -> [f64; N] {
    if y == 0.0 {
        return [1.0; N];
    }
    if y.fract() == 0.0 && (1.0..=128.0).contains(&y) {
        let mut n = y as u32;
        let (mut result, mut base) = ([1.0; N], x);
        loop {
            if n & 1 != 0 {
                for (r, b) in result.iter_mut().zip(&base) {
                    *r *= b;
                }
            }
            n >>= 1;
            if n == 0 {
                return result;
            }
            for b in &mut base {
                *b *= *b;
            }
        }
    }
    let mut out = x;
    for v in &mut out {
        *v = v.powf(y);
    }
    out
}

/// The lighting equation for one vertex.
pub fn light_vertex(l: &Lighting, eye: DVec4, n: DVec3, color: [f32; 4]) -> LitColors {
    let mut out = LitColors { primary: [[0.0; 4]; 2], secondary: [[0.0; 4]; 2] };
    let faces = if l.two_side { 2 } else { 1 };
    for f in 0..faces {
        let m = l.material(f, color);
        let (mut c, spec) = l.face_color(&m, eye, if f == 0 { n } else { -n });
        if !l.separate {
            c += spec;
            c.w = m.diffuse[3] as f64;
        }
        out.primary[f] = c.to_array();
        out.secondary[f] = if l.separate { spec.to_array() } else { [0.0; 4] };
    }
    if faces == 1 {
        out.primary[1] = out.primary[0];
        out.secondary[1] = out.secondary[0];
    }
    out
}
