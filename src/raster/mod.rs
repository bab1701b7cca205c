//! Rasterization (GL 1.5 chapter 3): window-space primitives to fragments.
//!
//! Takes: window-space vertices of points, segments and triangles as
//! [`Corner`]s (the attributes the fragment stage consumes, packed), and
//! the rectangle of pixels they may touch. Hands on: spans
//! of fragments ([`crate::fragment::Span`]) with interpolated depth and
//! attributes, to [`crate::fragment`].
//!
//! Triangles are snapped to fixed point with [`SUBPIXEL_BITS`] bits and
//! covered by exact integer edge functions with one tie-break rule, so
//! triangles that share an edge cover each pixel on it exactly once.

pub mod crew;
pub mod lanes;
pub mod line;
pub mod point;
pub mod triangle;

use crate::vertex::slot;

/// Sub-pixel precision of vertex positions (`GL_SUBPIXEL_BITS`).
pub const SUBPIXEL_BITS: u32 = 8;
pub const SUBPIXEL_SCALE: f64 = (1 << SUBPIXEL_BITS) as f64;

/// A vertex in window coordinates (§2.11.1), with 1/w_c for perspective-
/// correct interpolation (§3.5.1) and its attributes.
#[derive(Clone, Copy, Debug)]
pub struct WindowVertex {
    pub x: f64,
    pub y: f64,
    /// Window z in [0, 1] (depth range applied).
    pub z: f64,
    pub inv_w: f64,
    pub attrs: [f64; slot::COUNT],
}

/// A window-space vertex as the rasterizers take it: position, depth,
/// 1/w_c, and the attributes the fragment stage consumes, packed: the k-th
/// value is that of the k-th slot [`AttrMask::iter`] lists. Draws pack
/// their window vertices so (a batch of primitives carries only the values
/// that will be interpolated).
#[derive(Clone, Copy, Debug)]
pub struct Corner<'a> {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub inv_w: f64,
    pub attrs: &'a [f64],
}

/// Which attribute slots the fragment stage consumes: only these are
/// interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AttrMask {
    /// Half-open ranges of slots, at most a few.
    pub ranges: [(usize, usize); 8],
    pub count: usize,
    /// Whether the fragment stage reads window z (the depth test does;
    /// nothing else): triangles skip interpolating it otherwise.
    pub depth: bool,
}

impl AttrMask {
    /// The slots of `ranges`, with window z.
    pub fn new(ranges: &[(usize, usize)]) -> Self {
        let mut m = AttrMask { ranges: [(0, 0); 8], count: 0, depth: true };
        for &r in ranges {
            m.add(r);
        }
        m
    }

    /// Adds a range of slots (ignored past the eighth).
    pub fn add(&mut self, r: (usize, usize)) {
        if self.count < self.ranges.len() {
            self.ranges[self.count] = r;
            self.count += 1;
        }
    }

    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.ranges[..self.count].iter().flat_map(|&(a, b)| a..b)
    }
}
