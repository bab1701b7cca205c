//! Rasterization state (GL 1.5 §3.3–3.5, tables 6.12–6.14): point size,
//! line width, face culling, polygon modes, and the shading model (§2.14.7).

use super::GlResult;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

/// Range of non-antialiased point sizes and line widths (`GL_ALIASED_*_RANGE`).
pub const ALIASED_SIZE_RANGE: [f32; 2] = [1.0, 64.0];

#[derive(Clone, Debug)]
pub struct RasterizationState {
    pub point_size: f32,
    pub line_width: f32,
    pub point_smooth: bool,
    pub line_smooth: bool,
    pub polygon_smooth: bool,
    pub line_stipple: bool,
    pub polygon_stipple: bool,
    pub cull_face: bool,
    pub cull_face_mode: GLenum,
    pub front_face: GLenum,
    /// `[front, back]`: GL_POINT, GL_LINE or GL_FILL.
    pub polygon_mode: [GLenum; 2],
    pub shade_model: GLenum,
    /// `glPolygonOffset(factor, units)` (§3.5.5).
    pub polygon_offset: [f32; 2],
    /// `GL_POLYGON_OFFSET_POINT`, `_LINE`, `_FILL`.
    pub polygon_offset_enabled: [bool; 3],
    /// `glPixelZoom(x, y)` (§3.6.4).
    pub pixel_zoom: [f32; 2],
    /// `glLineStipple(factor, pattern)` (§3.4.2): factor clamped to [1, 256].
    pub line_stipple_factor: i32,
    pub line_stipple_pattern: u16,
    /// `glPolygonStipple` (§3.5.6): row y mod 32, bit x mod 32 (bit 0 is
    /// the row's first pixel). Initially all ones.
    pub polygon_stipple_pattern: [u32; 32],
    /// Multisample state (§3.2.1, §4.1.3). softgl's framebuffers have no
    /// sample buffers (`GL_SAMPLE_BUFFERS` is 0), so by the spec these
    /// flags and the coverage value are kept and queried but change no
    /// fragment.
    pub multisample: Multisample,
    /// `glPointParameter` (GL 1.4 §3.3): `GL_POINT_SIZE_MIN`, `_MAX`,
    /// `GL_POINT_FADE_THRESHOLD_SIZE` and `GL_POINT_DISTANCE_ATTENUATION`.
    pub point_size_min: f32,
    pub point_size_max: f32,
    pub point_fade_threshold: f32,
    pub point_distance_attenuation: [f32; 3],
}

/// `GL_MULTISAMPLE`, `GL_SAMPLE_ALPHA_TO_COVERAGE`, `GL_SAMPLE_ALPHA_TO_ONE`,
/// `GL_SAMPLE_COVERAGE` and `glSampleCoverage(value, invert)` (table 6.15).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Multisample {
    pub enabled: bool,
    pub alpha_to_coverage: bool,
    pub alpha_to_one: bool,
    pub coverage: bool,
    pub coverage_value: f32,
    pub coverage_invert: bool,
}

impl Default for Multisample {
    fn default() -> Self {
        Multisample {
            enabled: true,
            alpha_to_coverage: false,
            alpha_to_one: false,
            coverage: false,
            coverage_value: 1.0,
            coverage_invert: false,
        }
    }
}

impl Multisample {
    /// `glSampleCoverage` (§4.1.3): the value is clamped to [0, 1].
    pub fn set_coverage(&mut self, value: f32, invert: bool) {
        self.coverage_value = if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) };
        self.coverage_invert = invert;
    }
}

impl Default for RasterizationState {
    fn default() -> Self {
        RasterizationState {
            point_size: 1.0,
            line_width: 1.0,
            point_smooth: false,
            line_smooth: false,
            polygon_smooth: false,
            line_stipple: false,
            polygon_stipple: false,
            cull_face: false,
            cull_face_mode: GL_BACK,
            front_face: GL_CCW,
            polygon_mode: [GL_FILL, GL_FILL],
            shade_model: GL_SMOOTH,
            polygon_offset: [0.0, 0.0],
            polygon_offset_enabled: [false; 3],
            pixel_zoom: [1.0, 1.0],
            line_stipple_factor: 1,
            line_stipple_pattern: 0xFFFF,
            polygon_stipple_pattern: [u32::MAX; 32],
            multisample: Multisample::default(),
            point_size_min: 0.0,
            point_size_max: ALIASED_SIZE_RANGE[1],
            point_fade_threshold: 1.0,
            point_distance_attenuation: [1.0, 0.0, 0.0],
        }
    }
}

impl RasterizationState {
    /// `glPointSize`: sizes ≤ 0 (and NaN) are `GL_INVALID_VALUE` (§3.3).
    pub fn set_point_size(&mut self, size: f32) -> GlResult {
        if !(size > 0.0) {
            return Err(GL_INVALID_VALUE);
        }
        self.point_size = size;
        Ok(())
    }

    /// `glLineWidth`: widths ≤ 0 (and NaN) are `GL_INVALID_VALUE` (§3.4).
    pub fn set_line_width(&mut self, width: f32) -> GlResult {
        if !(width > 0.0) {
            return Err(GL_INVALID_VALUE);
        }
        self.line_width = width;
        Ok(())
    }

    pub fn set_cull_face(&mut self, mode: GLenum) -> GlResult {
        if !matches!(mode, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK) {
            return Err(GL_INVALID_ENUM);
        }
        self.cull_face_mode = mode;
        Ok(())
    }

    pub fn set_front_face(&mut self, mode: GLenum) -> GlResult {
        if !matches!(mode, GL_CW | GL_CCW) {
            return Err(GL_INVALID_ENUM);
        }
        self.front_face = mode;
        Ok(())
    }

    pub fn set_polygon_mode(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return Err(GL_INVALID_ENUM);
        }
        match face {
            GL_FRONT => self.polygon_mode[0] = mode,
            GL_BACK => self.polygon_mode[1] = mode,
            GL_FRONT_AND_BACK => self.polygon_mode = [mode, mode],
            _ => return Err(GL_INVALID_ENUM),
        }
        Ok(())
    }

    pub fn set_shade_model(&mut self, mode: GLenum) -> GlResult {
        if !matches!(mode, GL_FLAT | GL_SMOOTH) {
            return Err(GL_INVALID_ENUM);
        }
        self.shade_model = mode;
        Ok(())
    }

    /// Whether point sizes depend on the eye distance: any attenuation but
    /// the initial `(1, 0, 0)`.
    pub fn point_attenuation(&self) -> bool {
        self.point_distance_attenuation != [1.0, 0.0, 0.0]
    }

    /// The point size rasterization uses for a vertex at eye distance `d`
    /// (GL 1.4 §3.3): size · √(1 / (a + b·d + c·d²)) clamped to
    /// [`GL_POINT_SIZE_MIN`, `GL_POINT_SIZE_MAX`], then to the aliased
    /// range (the clamp applies without attenuation too). Without sample
    /// buffers the fade threshold does not apply.
    pub fn derived_point_size(&self, d: f64) -> i32 {
        let derived = if self.point_attenuation() {
            let [a, b, c] = self.point_distance_attenuation.map(|v| v as f64);
            self.point_size as f64 * (1.0 / (a + b * d + c * d * d)).sqrt()
        } else {
            self.point_size as f64
        };
        // A non-positive or NaN denominator gives no finite size: take the
        // largest allowed.
        let derived = if derived.is_nan() { f64::INFINITY } else { derived };
        let clamped = derived.min(self.point_size_max as f64).max(self.point_size_min as f64);
        aliased_size(clamped as f32)
    }

    /// `glPointParameterfv(pname, params)`: `GL_INVALID_VALUE` for a
    /// negative size or threshold, `GL_INVALID_ENUM` for another `pname`
    /// (or the attenuation from a scalar command, `vector` false).
    pub fn set_point_parameter(&mut self, pname: GLenum, params: &[f32], vector: bool) -> GlResult {
        use crate::ffi::ext_enums::*;
        let v = *params.first().ok_or(GL_INVALID_VALUE)?;
        match pname {
            GL_POINT_DISTANCE_ATTENUATION if vector => {
                let p: [f32; 3] = params.get(..3).and_then(|p| p.try_into().ok()).ok_or(GL_INVALID_VALUE)?;
                self.point_distance_attenuation = p;
                return Ok(());
            }
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => {}
            _ => return Err(GL_INVALID_ENUM),
        }
        if !(v >= 0.0) {
            return Err(GL_INVALID_VALUE);
        }
        match pname {
            GL_POINT_SIZE_MIN => self.point_size_min = v,
            GL_POINT_SIZE_MAX => self.point_size_max = v,
            _ => self.point_fade_threshold = v,
        }
        Ok(())
    }

    pub fn aliased_line_width(&self) -> i32 {
        aliased_size(self.line_width)
    }
}

fn aliased_size(v: f32) -> i32 {
    (v.clamp(ALIASED_SIZE_RANGE[0], ALIASED_SIZE_RANGE[1]).round() as i32).max(1)
}
