//! Automatic mipmap generation (GL 1.5 §3.8.8, "Automatic Mipmap
//! Generation"; sizes for non-power-of-two images as
//! ARB_texture_non_power_of_two).
//!
//! Takes: a texture object whose `level_base` image (of one face) was just
//! specified or changed while `GL_GENERATE_MIPMAP` is true. Hands on: levels
//! `level_base + 1 ..= p` (`p = level_base + ⌊log2(max(w, h, d))⌋`)
//! replaced by derived images of the same internal format and border, each
//! axis `max(1, ⌊size/2⌋)` of the level before. Reads nothing else; other
//! levels are left as they are.
//!
//! The filter is a box: each derived texel is the average of the texels of
//! the level before that its footprint covers, weighted by the covered
//! fraction (for an even size, the 2×2 (×2) average; for an odd size the
//! footprint is 2 + 1/n texels wide and its edge texels count in part).
//! Border texels are filtered the same way along the border. Each derived
//! level is quantised to the internal format's precision, as every stored
//! texel is.

use super::image::InternalFormat;
use super::object::{TextureObject, MAX_LEVELS};
use super::Image;

/// The source texels (stored indices) and weights of each stored index of
/// an axis reduced from `ns` to `nd` interior texels with `b` border
/// texels on either side.
fn axis_weights(ns: usize, nd: usize, b: usize) -> Vec<Vec<(usize, f64)>> {
    (0..nd + 2 * b)
        .map(|d| {
            if d < b {
                return vec![(d, 1.0)];
            }
            if d >= nd + b {
                return vec![(d - nd + ns, 1.0)];
            }
            // Interior texel i covers [i·ns/nd, (i+1)·ns/nd) of the source,
            // in units of 1/nd: [i·ns, (i+1)·ns).
            let i = d - b;
            let (lo, hi) = (i * ns, (i + 1) * ns);
            (lo / nd..hi.div_ceil(nd))
                .map(|t| {
                    let covered = hi.min((t + 1) * nd) - lo.max(t * nd);
                    (t + b, covered as f64 / ns as f64)
                })
                .collect()
        })
        .collect()
}

/// The image one level below `src`: halved sizes, filtered texels.
pub fn reduce(src: &Image, format: &InternalFormat) -> Image {
    let dims = src.dims as usize;
    let sizes = [src.width, src.height, src.depth];
    let next = |k: usize| if k < dims { (sizes[k] / 2).max(1) } else { 1 };
    let (w, h, d) = (next(0), next(1), next(2));
    let border = |k: usize| if k < dims { src.border as usize } else { 0 };
    let weights: Vec<_> = [(w, 0), (h, 1), (d, 2)]
        .iter()
        .map(|&(n, k)| axis_weights(sizes[k].max(1) as usize, n as usize, border(k)))
        .collect();
    let [sw, sh, _] = src.stored_size().map(|s| s as usize);
    let (dw, dh, dd) = (weights[0].len(), weights[1].len(), weights[2].len());
    let mut texels = Vec::with_capacity(dw * dh * dd);
    for wk in &weights[2] {
        for wj in &weights[1] {
            for wi in &weights[0] {
                let mut acc = [0.0f64; 4];
                for &(k, fk) in wk {
                    for &(j, fj) in wj {
                        let row = (k * sh + j) * sw;
                        for &(i, fi) in wi {
                            let f = fk * fj * fi;
                            let t = src.texels[row + i];
                            for c in 0..4 {
                                acc[c] += f * t[c] as f64;
                            }
                        }
                    }
                }
                texels.push(format.quantize(acc));
            }
        }
    }
    Image { width: w, height: h, depth: d, texels, ..src.clone_header() }
}

impl Image {
    /// The image's description without its texels.
    fn clone_header(&self) -> Image {
        Image {
            dims: self.dims,
            width: self.width,
            height: self.height,
            depth: self.depth,
            border: self.border,
            internal_format: self.internal_format,
            base: self.base,
            texels: Vec::new(),
            packed: Default::default(),
        }
    }
}

/// Regenerates levels `level_base + 1 ..= p` of `face` from its
/// `level_base` image (nothing if that level has no image, or its
/// internal format is unknown).
pub fn generate(obj: &mut TextureObject, face: usize) {
    let base = obj.params.base_level;
    if base < 0 || base as usize >= MAX_LEVELS {
        return;
    }
    let base = base as usize;
    let Some(src) = obj.image(face, base) else { return };
    let Some(format) = InternalFormat::parse(src.internal_format) else { return };
    let largest = src.width.max(src.height).max(src.depth).max(1);
    let p = (base + (31 - largest.leading_zeros()) as usize).min(MAX_LEVELS - 1);
    let mut prev = src.clone();
    for level in base + 1..=p {
        let next = reduce(&prev, &format);
        obj.faces[face][level] = Some(next.clone());
        prev = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::enums::*;
    use crate::texture::{BaseFormat, Target};

    fn image(dims: u8, w: i32, h: i32, border: i32, texels: Vec<[f32; 4]>) -> Image {
        Image {
            dims,
            width: w,
            height: h,
            depth: 1,
            border,
            internal_format: GL_RGBA,
            base: BaseFormat::Rgba,
            texels,
            packed: Default::default(),
        }
    }

    fn rgba8() -> InternalFormat {
        InternalFormat::parse(GL_RGBA8).unwrap()
    }

    fn grey(v: u8) -> [f32; 4] {
        [v as f32 / 255.0; 4]
    }

    #[test]
    fn even_sizes_average_two_by_two() {
        let src = image(2, 2, 2, 0, vec![grey(0), grey(10), grey(20), grey(31)]);
        let out = reduce(&src, &rgba8());
        assert_eq!((out.width, out.height), (1, 1));
        // (0 + 10 + 20 + 31)/4 = 15.25 → 15.
        assert_eq!(out.texels, vec![grey(15)]);
    }

    #[test]
    fn odd_sizes_weight_the_partly_covered_texel() {
        // 3 → 1: weights 1/3 each; 5 → 2: [1, 1, .5] and [.5, 1, 1] over 2.5.
        let w = axis_weights(3, 1, 0);
        assert_eq!(w, vec![vec![(0, 1.0 / 3.0), (1, 1.0 / 3.0), (2, 1.0 / 3.0)]]);
        let w = axis_weights(5, 2, 0);
        assert_eq!(w[0], vec![(0, 0.4), (1, 0.4), (2, 0.2)]);
        assert_eq!(w[1], vec![(2, 0.2), (3, 0.4), (4, 0.4)]);
        let src = image(1, 3, 1, 0, vec![grey(0), grey(30), grey(90)]);
        let out = reduce(&src, &rgba8());
        assert_eq!((out.width, out.texels.clone()), (1, vec![grey(40)]));
    }

    #[test]
    fn every_weight_row_sums_to_one() {
        for ns in 1..40 {
            let nd = (ns / 2).max(1);
            for row in axis_weights(ns, nd, 1) {
                let s: f64 = row.iter().map(|(_, w)| w).sum();
                assert!((s - 1.0).abs() < 1e-12, "ns {ns}: {s}");
            }
        }
    }

    #[test]
    fn borders_are_filtered_along_the_edge() {
        // 2×2 interior with a border: 4×4 stored, border texels 100, interior 0 and 200.
        let mut t = vec![grey(100); 16];
        t[5] = grey(0);
        t[6] = grey(200);
        t[9] = grey(0);
        t[10] = grey(200);
        let out = reduce(&image(2, 2, 2, 1, t), &rgba8());
        assert_eq!(out.stored_size(), [3, 3, 1]);
        assert_eq!(out.texel(0, 0, 0), grey(100));
        assert_eq!(out.texel(-1, 0, 0), grey(100));
        assert_eq!(out.texel(0, -1, 0), grey(100));
    }

    #[test]
    fn generation_fills_levels_down_to_one_texel() {
        let mut obj = TextureObject::new(1, Target::T2D);
        obj.faces[0][0] = Some(image(2, 4, 2, 0, vec![grey(255); 8]));
        generate(&mut obj, 0);
        let sizes: Vec<_> = (0..4).map(|l| obj.image(0, l).map(|i| (i.width, i.height))).collect();
        assert_eq!(sizes, vec![Some((4, 2)), Some((2, 1)), Some((1, 1)), None]);
        assert_eq!(obj.image(0, 2).unwrap().texels, vec![grey(255)]);
        obj.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!(obj.is_complete());
    }
}
