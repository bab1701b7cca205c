//! Per-vertex operations (GL 1.5 §2.6–2.12): vertices arrive from
//! immediate mode ([`immediate`]) or client arrays ([`arrays`]), are
//! transformed to clip coordinates with their attributes ([`transform`]),
//! assembled into primitives ([`assemble`]) and handed to [`crate::clip`]
//! and [`crate::raster`] by [`primitive`].
//!
//! Reads: current attributes, the matrix stacks (through [`derived`]),
//! shading and polygon state.

pub mod arrays;
pub mod assemble;
pub mod deferred;
pub mod derived;
pub mod fog;
pub mod immediate;
pub mod lighting;
pub mod pending;
pub mod primitive;
pub mod raster_pos;
pub mod texgen;
pub mod transform;

/// Attribute slots of a vertex, in the order clipping and interpolation see
/// them: primary colour, secondary colour, texture coordinates per unit, fog.
pub mod slot {
    use crate::state::transform::MAX_TEXTURE_UNITS;
    pub const COLOR: usize = 0;
    pub const SECONDARY: usize = 4;
    pub const TEX: usize = 8;
    pub const FOG: usize = TEX + 4 * MAX_TEXTURE_UNITS;
    /// Back-face colours of two-sided lighting; the rasterizer moves them
    /// into COLOR and SECONDARY for back-facing polygons (§2.14.1).
    pub const BACK_COLOR: usize = FOG + 1;
    pub const BACK_SECONDARY: usize = BACK_COLOR + 4;
    /// The eye-coordinate distance of the vertex when point sizes are
    /// attenuated by it (GL 1.4 §3.3); 0 otherwise.
    pub const EYE_DISTANCE: usize = BACK_SECONDARY + 4;
    pub const COUNT: usize = EYE_DISTANCE + 1;

    /// Whether slot `s` holds a texture coordinate.
    #[inline]
    pub fn is_tex(s: usize) -> bool {
        (TEX..FOG).contains(&s)
    }
}

/// A vertex after the per-vertex stage: clip coordinates and attributes,
/// both in `f64` (what the vertex stage computes, unrounded).
#[derive(Clone, Copy, Debug)]
pub struct Vertex {
    pub clip: [f64; 4],
    pub attrs: [f64; slot::COUNT],
    /// The edge flag (§2.6.2), for polygon modes LINE and POINT.
    pub edge: bool,
    /// [`crate::clip::ClipPlanes::surely_inside_polygon`] of `clip` (the draw's
    /// polygon clip planes), where the stage that made the vertex has
    /// computed it (an array draw does, once per vertex, so that a vertex
    /// shared by several triangles is tested once); `None` where not known.
    pub inside: Option<bool>,
}

impl Vertex {
    pub fn is_finite(&self) -> bool {
        self.clip.iter().all(|c| c.is_finite())
    }

    pub fn color(&self) -> [f64; 4] {
        let a = &self.attrs;
        [a[slot::COLOR], a[slot::COLOR + 1], a[slot::COLOR + 2], a[slot::COLOR + 3]]
    }
}
