//! Pixel-transfer operations (GL 1.5 §3.6.5, used by §3.6.4 `glDrawPixels`,
//! §4.3.3 `glCopyPixels`, §4.3.2 `glReadPixels` and §3.8.1 texture
//! images): arithmetic on components, RGBA-to-RGBA lookup, index shift and
//! offset and index lookup.
//!
//! Takes one group: an RGBA colour (reals), a depth, a colour index or a
//! stencil index. Hands on the transferred value; the final clamping
//! (to [0, 1], or the index's bits) is the caller's, at its conversion.
//! Reads [`PixelTransferState`] only. Arithmetic is `f64`.

use crate::state::pixel_transfer::PixelTransferState;

/// Looks a component in [0, 1] up in a colour map: clamped, scaled by the
/// table size minus one and rounded to the nearest entry (§3.6.5).
fn lookup_component(map: &[f32], c: f64) -> f64 {
    let n = map.len().max(1);
    let i = (c.clamp(0.0, 1.0) * (n - 1) as f64).round() as usize;
    map.get(i).copied().unwrap_or(0.0) as f64
}

/// Looks an index up in an index map: its integer part masked by the
/// table size minus one (sizes are powers of two, §3.6.3).
fn lookup_index(map: &[f32], index: f64) -> f64 {
    let mask = map.len().max(1) as i64 - 1;
    let i = if index.is_finite() { index.floor() as i64 } else { 0 } & mask;
    map.get(i as usize).copied().unwrap_or(0.0) as f64
}

impl PixelTransferState {
    /// Whether every operation leaves RGBA groups as they are (scale 1,
    /// bias 0, no colour map): readbacks can then copy bytes.
    pub fn is_identity_for_color(&self) -> bool {
        self.scale == [1.0; 4] && self.bias == [0.0; 4] && !self.map_color
    }

    /// An RGBA group: `c·scale + bias` per component, then, with
    /// `GL_MAP_COLOR`, the R→R, G→G, B→B and A→A tables.
    pub fn color(&self, rgba: [f64; 4]) -> [f64; 4] {
        let mut out = [0.0; 4];
        for k in 0..4 {
            let v = rgba[k] * self.scale[k] as f64 + self.bias[k] as f64;
            out[k] = if self.map_color { lookup_component(&self.maps[6 + k], v) } else { v };
        }
        out
    }

    /// A depth: `d·scale + bias`.
    pub fn depth(&self, d: f64) -> f64 {
        d * self.depth_scale as f64 + self.depth_bias as f64
    }

    /// An index shifted by `GL_INDEX_SHIFT` bits (right for a negative
    /// shift, keeping the fraction) plus `GL_INDEX_OFFSET`.
    fn shifted(&self, index: f64) -> f64 {
        index * 2f64.powi(self.index_shift.clamp(-1100, 1100)) + self.index_offset as f64
    }

    /// A colour index in RGBA mode: shifted and offset, then converted by
    /// the I→R, I→G, I→B and I→A tables (always, §3.6.5).
    pub fn index_to_rgba(&self, index: f64) -> [f64; 4] {
        let i = self.shifted(index);
        [2, 3, 4, 5].map(|m| lookup_index(&self.maps[m], i))
    }

    /// A stencil index: shifted and offset, then, with `GL_MAP_STENCIL`,
    /// the S→S table. The caller masks it to the stencil bits.
    pub fn stencil(&self, index: f64) -> f64 {
        let i = self.shifted(index);
        if self.map_stencil {
            lookup_index(&self.maps[1], i)
        } else {
            i
        }
    }
}

/// The integer part of a transferred stencil index, as the low eight bits
/// a stencil buffer keeps.
pub fn stencil_bits(index: f64) -> u8 {
    if index.is_finite() {
        (index.floor() as i64 & 0xFF) as u8
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::enums::*;

    #[test]
    fn the_initial_state_changes_no_colour_and_maps_indices_to_zero() {
        let p = PixelTransferState::default();
        assert!(p.is_identity_for_color());
        assert_eq!(p.color([0.25, 0.5, -1.0, 2.0]), [0.25, 0.5, -1.0, 2.0]);
        assert_eq!(p.index_to_rgba(7.0), [0.0; 4]);
        assert_eq!(p.stencil(7.0), 7.0);
    }

    #[test]
    fn scale_bias_then_colour_map() {
        let mut p = PixelTransferState::default();
        p.set(GL_RED_SCALE, 2.0).unwrap();
        p.set(GL_GREEN_BIAS, 0.25).unwrap();
        assert_eq!(p.color([0.25, 0.5, 0.0, 1.0]), [0.5, 0.75, 0.0, 1.0]);
        p.set_map(GL_PIXEL_MAP_R_TO_R, &[1.0, 0.5, 0.0]).unwrap();
        p.set(GL_MAP_COLOR, 1.0).unwrap();
        // Red 0.5 → entry round(0.5 · 2) = 1; green 0.75 → the one-entry G map's 0.
        assert_eq!(p.color([0.25, 0.5, 0.0, 1.0]), [0.5, 0.0, 0.0, 0.0]);
        // Out of range components clamp before the lookup.
        assert_eq!(p.color([9.0, 0.0, 0.0, 0.0])[0], 0.0);
    }

    #[test]
    fn indices_shift_offset_and_mask_into_their_tables() {
        let mut p = PixelTransferState::default();
        p.set_map(GL_PIXEL_MAP_I_TO_R, &[0.0, 0.25, 0.5, 1.0]).unwrap();
        assert_eq!(p.index_to_rgba(2.0)[0], 0.5);
        assert_eq!(p.index_to_rgba(6.0)[0], 0.5, "masked by size − 1");
        p.set(GL_INDEX_SHIFT, 1.0).unwrap();
        p.set(GL_INDEX_OFFSET, 1.0).unwrap();
        assert_eq!(p.index_to_rgba(1.0)[0], 1.0, "1 << 1 + 1 = 3");
        p.set(GL_INDEX_SHIFT, -1.0).unwrap();
        assert_eq!(p.stencil(5.0), 3.5, "a right shift keeps the fraction");
        assert_eq!(stencil_bits(3.5), 3);
        p.set_map(GL_PIXEL_MAP_S_TO_S, &[9.0, 8.0]).unwrap();
        p.set(GL_MAP_STENCIL, 1.0).unwrap();
        assert_eq!(p.stencil(5.0), 8.0);
        assert_eq!(stencil_bits(-1.0), 255);
    }
}
