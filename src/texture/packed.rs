//! An image's texels as 8-bit words, for the fixed-point sampler of
//! `GL_FASTEST` ([`super::sample_fixed`]).
//!
//! Takes the stored `[f32; 4]` texels of an [`Image`]; hands on
//! ([`Image::packed`]) one 32-bit word per texel, stored components 0 to 3
//! at bits 0, 8, 16 and 24, each `round(255 · c)` (which component a base
//! format reads is table 3.21's, [`super::env::source_component`]), and
//! ([`Image::pairs`]) for a 2D image each texel's word beside its right
//! neighbour's as the wrap mode on s finds it, so that one 64-bit load
//! reads both horizontal taps of LINEAR. Both are made the first time a
//! draw asks for them and kept until the texels change
//! ([`Image::texels_mut`] drops them). They are derived from the texels,
//! not part of the image's value: every two compare equal, and a clone
//! starts empty (they are made again if needed). Allocation failure gives
//! `None` (the caller then samples another way), never a panic.

use super::Image;
use std::sync::OnceLock;

/// The most pair entries kept for one image (32 MiB): a larger image's
/// taps are read one by one instead.
pub const MAX_PAIRS: usize = 1 << 22;

/// The packed copies of an image's texels.
#[derive(Default)]
pub struct PackedTexels {
    words: OnceLock<Vec<u32>>,
    /// For wrap modes that take the next index modulo the width (REPEAT),
    /// and that clamp it to the edge (the others).
    pairs: [OnceLock<Vec<u64>>; 2],
}

impl Clone for PackedTexels {
    fn clone(&self) -> Self {
        PackedTexels::default()
    }
}

impl PartialEq for PackedTexels {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for PackedTexels {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.words.get().is_some() { "PackedTexels(made)" } else { "PackedTexels(none)" })
    }
}

/// A vector of `n` values from `f`, or an empty one where the memory
/// cannot be had.
fn filled<T>(n: usize, f: impl FnMut(usize) -> T) -> Vec<T> {
    let mut v = Vec::new();
    if v.try_reserve_exact(n).is_ok() {
        v.extend((0..n).map(f));
    }
    v
}

impl Image {
    /// The texels as 8-bit words, made on the first call; `None` when
    /// their memory cannot be had.
    pub fn packed(&self) -> Option<&[u32]> {
        let words = self.packed.words.get_or_init(|| {
            filled(self.texels.len(), |k| {
                let t = self.texels[k];
                let c = |i: usize, v: f32| -> u32 {
                    // Stored texels lie in [0, 1]; a comparison keeps any
                    // other value in range (a NaN becomes 0).
                    let v = if v > 0.0 { v } else { 0.0 };
                    let v = if v < 1.0 { v } else { 1.0 };
                    ((v * 255.0 + 0.5) as u32) << (8 * i)
                };
                c(0, t[0]) | c(1, t[1]) | c(2, t[2]) | c(3, t[3])
            })
        });
        (words.len() == self.texels.len() && !words.is_empty()).then_some(words.as_slice())
    }

    /// For a borderless 2D image of width w: rows of `w + 1` entries, entry
    /// `i + 1` of row j the word of texel `(i, j)` in its low half and of
    /// texel `(i + 1, j)` in its high half, for i from −1 to w − 1, with
    /// both indices wrapped as REPEAT wraps them (`repeat`) or clamped to
    /// `[0, w − 1]` (CLAMP_TO_EDGE, and MIRRORED_REPEAT, whose LINEAR taps
    /// clamp at the edges). `None` for other images, above [`MAX_PAIRS`]
    /// entries, or when the memory cannot be had.
    pub fn pairs(&self, repeat: bool) -> Option<&[u64]> {
        let (w, h) = (self.width.max(0) as usize, self.height.max(0) as usize);
        let n = (w + 1).checked_mul(h)?;
        if self.dims != 2 || self.border != 0 || n > MAX_PAIRS || w == 0 {
            return None;
        }
        let words = self.packed()?.get(..w * h)?;
        let pairs = self.packed.pairs[usize::from(!repeat)].get_or_init(|| {
            let wrap = |i: isize| -> usize {
                if repeat {
                    i.rem_euclid(w as isize) as usize
                } else {
                    i.clamp(0, w as isize - 1) as usize
                }
            };
            filled(n, |e| {
                let (j, i) = (e / (w + 1), (e % (w + 1)) as isize - 1);
                let row = &words[j * w..(j + 1) * w];
                u64::from(row[wrap(i)]) | u64::from(row[wrap(i + 1)]) << 32
            })
        });
        (pairs.len() == n).then_some(pairs.as_slice())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::BaseFormat;

    fn image(w: i32, h: i32, texels: Vec<[f32; 4]>) -> Image {
        Image { dims: 2, width: w, height: h, depth: 1, border: 0, internal_format: 0x8058, base: BaseFormat::Rgba, texels, packed: Default::default() }
    }

    #[test]
    fn packed_texels_hold_the_stored_components_and_follow_a_change_of_them() {
        let mut img = image(2, 1, vec![[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.5]]);
        assert_eq!(img.packed(), Some(&[0xFF00_00FF, 0x80FF_0000][..]));
        img.texels_mut()[0] = [0.0, 1.0, 0.0, 0.0];
        assert_eq!(img.packed(), Some(&[0x0000_FF00, 0x80FF_0000][..]));
    }

    #[test]
    fn pairs_hold_each_texel_beside_its_wrapped_or_clamped_right_neighbour() {
        let img = image(3, 2, (0..6).map(|k| [k as f32 / 255.0, 0.0, 0.0, 0.0]).collect());
        let words = |k: u64, l: u64| k | l << 32;
        // Row 0 holds 0, 1, 2; row 1 holds 3, 4, 5.
        assert_eq!(img.pairs(true), Some(&[words(2, 0), words(0, 1), words(1, 2), words(2, 0), words(5, 3), words(3, 4), words(4, 5), words(5, 3)][..]));
        assert_eq!(img.pairs(false), Some(&[words(0, 0), words(0, 1), words(1, 2), words(2, 2), words(3, 3), words(3, 4), words(4, 5), words(5, 5)][..]));
    }

    #[test]
    fn pairs_are_not_kept_for_images_above_the_limit() {
        let img = image(4096, 4096, vec![[0.0; 4]; 1]);
        assert_eq!(img.pairs(true), None);
    }
}
