//! The depth buffer (GL 1.5 §4.1.5): one unsigned integer per pixel,
//! `2ⁿ − 1` representing 1.0, owned by the context.

use super::storage::Storage;

#[derive(Debug, Clone)]
pub struct DepthBuffer {
    pub bits: u32,
    pub width: i32,
    pub height: i32,
    /// Rows `y0..y0 + rows` of the buffer (all of it but in a band).
    pub data: Storage<u32>,
    pub y0: i32,
}

impl DepthBuffer {
    pub fn new(bits: u32, width: i32, height: i32) -> Self {
        let n = width.max(0) as usize * height.max(0) as usize;
        DepthBuffer { bits, width, height, data: Storage::zeroed(n), y0: 0 }
    }

    /// The stored value that represents 1.0.
    pub fn max_value(&self) -> u32 {
        if self.bits >= 32 {
            u32::MAX
        } else {
            (1u32 << self.bits) - 1
        }
    }

    /// `round(z · (2ⁿ − 1))` for a window z in [0, 1] (§2.11.1).
    #[inline]
    pub fn to_fixed(&self, z: f64) -> u32 {
        self.to_fixed_fn().convert(z)
    }

    /// The conversion [`Self::to_fixed`] does, detached from the buffer so a
    /// span loop can hold it beside a mutable row.
    pub fn to_fixed_fn(&self) -> DepthConversion {
        DepthConversion { max: self.max_value() as f64 }
    }

    #[inline]
    pub fn index(&self, x: i32, y: i32) -> usize {
        (y - self.y0) as usize * self.width as usize + x as usize
    }

    /// Where the depth of `(x, y)` is in memory, for a prefetch (`None`
    /// outside the buffer or its band).
    fn pixel_ptr(&self, x: i32, y: i32) -> Option<*const u8> {
        if y < self.y0 || !(0..self.width).contains(&x) {
            return None;
        }
        self.data.get(self.index(x, y)).map(|d| (d as *const u32).cast())
    }

    /// Depths `x0..=x1` of rows `y0..=y1` clipped to the buffer (or its
    /// band) and width, for a prefetch (`None` if nothing is left).
    #[inline]
    pub fn row_walk(&self, x0: i32, x1: i32, y0: i32, y1: i32) -> Option<super::RowWalk> {
        let rows = (self.data.len() / self.width.max(1) as usize) as i32;
        let (ya, yb) = (y0.max(self.y0), y1.min(self.y0 + rows - 1));
        let (xa, xb) = (x0.max(0), x1.min(self.width - 1));
        if ya > yb || xa > xb {
            return None;
        }
        let step = self.width as isize * std::mem::size_of::<u32>() as isize;
        Some(super::RowWalk { left: self.pixel_ptr(xa, ya)?, right: self.pixel_ptr(xb, ya)?, step, rows: yb - ya + 1 })
    }

    pub fn row_mut(&mut self, y: i32) -> &mut [u32] {
        let (w, r) = (self.width as usize, (y - self.y0) as usize);
        &mut self.data[r * w..(r + 1) * w]
    }
}

/// Window z to depth-buffer fixed point: `round(clamp(z) · (2ⁿ − 1))`.
#[derive(Clone, Copy, Debug)]
pub struct DepthConversion {
    /// 2ᵇ − 1 for a b-bit buffer (b ≤ 32).
    max: f64,
}

impl DepthConversion {
    /// `⌊clamp(z, 0, 1)·max + ½⌋` (a NaN counts as 0, as `f64::max`
    /// gives), the window z as a stored depth.
    #[inline]
    pub fn convert(&self, z: f64) -> u32 {
        if self.narrow() {
            self.convert_as::<true>(z)
        } else {
            self.convert_as::<false>(z)
        }
    }

    /// Whether stored depths fit 31 bits: [`Self::convert_as`]'s `NARROW`.
    #[inline]
    pub fn narrow(&self) -> bool {
        self.max < 2_147_483_648.0
    }

    /// [`Self::convert`] with [`Self::narrow`] given, so that a span loop
    /// is split on it rather than testing it per lane.
    #[inline(always)]
    pub fn convert_as<const NARROW: bool>(&self, z: f64) -> u32 {
        // The clamp as comparisons (a NaN fails `z > 0`): no NaN checks in
        // span loops.
        let z = if z > 0.0 { z } else { 0.0 };
        let z = if z < 1.0 { z } else { 1.0 };
        let v = z * self.max + 0.5;
        // v lies in [0.5, max + 0.5], so its truncation is ⌊v⌋. Below 32
        // bits it fits i32, whose conversion from f64 vectorises (the u32
        // one has no vector instruction before AVX-512).
        if NARROW {
            // SAFETY: v < 2³¹.
            unsafe { v.to_int_unchecked::<i32>() as u32 }
        } else {
            // SAFETY: v ≤ 2³² − 0.5.
            unsafe { v.to_int_unchecked::<u32>() }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_conversion_is_the_rounded_clamped_product_for_every_depth_size() {
        for bits in [16u32, 24, 31, 32] {
            let max = ((1u64 << bits) - 1) as f64;
            let conv = DepthConversion { max };
            let reference = |z: f64| (z.clamp(0.0, 1.0) * max + 0.5).floor() as u64 as u32;
            let mut zs = vec![f64::NAN, -1.0, -0.0, 0.0, 1.0, 2.0, f64::INFINITY, f64::NEG_INFINITY, 0.5];
            // Values near every rounding boundary of the first and last levels,
            // and a sweep through the middle.
            for k in [0.0, 1.0, 2.0, max / 2.0, max - 1.0, max] {
                for d in [-0.5, -0.4999999, 0.0, 0.4999999, 0.5] {
                    zs.push((k + d) / max);
                }
            }
            zs.extend((0..10_000).map(|i| i as f64 / 9_999.0));
            for z in zs {
                let want = if z.is_nan() { 0 } else { reference(z) };
                assert_eq!(conv.convert(z), want, "{bits} bits, z = {z}");
            }
        }
    }
}
