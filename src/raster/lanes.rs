//! The element-wise loops of a triangle's interpolation (GL 1.5 §3.5.1)
//! over a span's lanes: an edge's weights along the span, the
//! perspective-correct weights (equation 3.4), and the plane of depth or
//! of an attribute through them.
//!
//! Contract:
//!
//! * **Takes** lanes of [`SPAN_MAX`] values and the span's length `len`.
//! * **Hands on** the first `len` lanes of the results. `AVX512`, the
//!   constant of the copy of [`crate::cpu::multiversioned!`] it is called
//!   from, chooses whole AVX-512 steps of eight lanes, which also compute
//!   the lanes from `len` up to [`padded`]`(len)` from whatever the inputs
//!   hold there; those hold no result (the perspective weights, results
//!   and inputs in one, are kept to the first `len`). Otherwise a loop over the first
//!   `len` lanes. Both do the same `f64` operations in the same order on
//!   each lane, so the same bits (the tests below compare them at every
//!   length); the steps have no one-by-one remainder, which for the spans
//!   of a mid-sized triangle ran as long as the vector loop.
//! * **Reads** no state. Never panics.

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;

use crate::fragment::{padded, PAD, SPAN_MAX};

/// One value per fragment of a span.
pub type Lane = [f64; SPAN_MAX];

/// `0, 1, 2, …` as `f64`, for stepping edge values along a span.
pub const LANE: Lane = {
    let mut l = [0.0; SPAN_MAX];
    let mut i = 0;
    while i < SPAN_MAX {
        l[i] = i as f64;
        i += 1;
    }
    l
};

/// `out[i] = (w + i·step) · inv_area`: an edge's barycentric weight at
/// each fragment, from its value `w` at the first and its `step` per
/// pixel, both integers that `f64` holds exactly with every sum.
#[inline(always)]
pub fn edge_weights<const AVX512: bool>(w: f64, step: f64, inv_area: f64, len: usize, out: &mut Lane) {
    #[cfg(target_arch = "x86_64")]
    if AVX512 {
        // SAFETY: `AVX512` is true only in the AVX-512 copy of a
        // multiversioned function, which runs only where the CPU has
        // AVX-512 F.
        unsafe { edge_weights_avx512(w, step, inv_area, padded(len), out) };
        return;
    }
    for (o, &k) in out[..len.min(SPAN_MAX)].iter_mut().zip(&LANE) {
        *o = (w + k * step) * inv_area;
    }
}

/// The perspective-correct weights (§3.5.1, equation 3.4) in place of the
/// linear ones `l1`, `l2` (the first vertex's being 1 − l1 − l2), with
/// each vertex's 1/w in `q`, and their interpolated 1/w into `inv_w`.
#[inline(always)]
pub fn perspective<const AVX512: bool>(l1: &mut Lane, l2: &mut Lane, inv_w: &mut Lane, q: [f64; 3], len: usize) {
    #[cfg(target_arch = "x86_64")]
    if AVX512 {
        // SAFETY: as in `edge_weights`.
        unsafe { perspective_avx512(l1, l2, inv_w, q, len) };
        return;
    }
    let len = len.min(SPAN_MAX);
    let weights = l1[..len].iter_mut().zip(&mut l2[..len]);
    for ((a, b), w) in weights.zip(&mut inv_w[..len]) {
        let t0 = (1.0 - *a - *b) * q[0];
        let t1 = *a * q[1];
        let t2 = *b * q[2];
        let sum = t0 + t1 + t2;
        let inv = 1.0 / sum;
        *w = sum;
        *a = t1 * inv;
        *b = t2 * inv;
    }
}

/// `out[i] = a0 + l1[i]·d1 + l2[i]·d2`: the value of a plane, depth in
/// window space or an attribute, at each fragment's weights.
#[inline(always)]
pub fn plane<const AVX512: bool>(out: &mut Lane, l1: &Lane, l2: &Lane, [a0, d1, d2]: [f64; 3], len: usize) {
    #[cfg(target_arch = "x86_64")]
    if AVX512 {
        // SAFETY: as in `edge_weights`.
        unsafe { plane_avx512(out, l1, l2, [a0, d1, d2], padded(len)) };
        return;
    }
    let len = len.min(SPAN_MAX);
    for ((o, &b1), &b2) in out[..len].iter_mut().zip(&l1[..len]).zip(&l2[..len]) {
        *o = a0 + b1 * d1 + b2 * d2;
    }
}

/// The start of each step of [`PAD`] lanes (one AVX-512 register of
/// `f64`) below `n` (a multiple of it, at most [`SPAN_MAX`]).
#[inline(always)]
fn step_starts(n: usize) -> impl Iterator<Item = usize> {
    (0..n.min(SPAN_MAX) / PAD).map(|s| s * PAD)
}

/// [`edge_weights`] over the first `n` lanes.
///
/// # Safety
/// The CPU has AVX-512 F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn edge_weights_avx512(w: f64, step: f64, inv_area: f64, n: usize, out: &mut Lane) {
    let (w, step, inv_area) = (_mm512_set1_pd(w), _mm512_set1_pd(step), _mm512_set1_pd(inv_area));
    for i in step_starts(n) {
        // SAFETY: i + PAD ≤ SPAN_MAX, the length of both arrays.
        unsafe {
            let k = _mm512_loadu_pd(LANE.as_ptr().add(i));
            let v = _mm512_mul_pd(_mm512_add_pd(w, _mm512_mul_pd(k, step)), inv_area);
            _mm512_storeu_pd(out.as_mut_ptr().add(i), v);
        }
    }
}

/// [`perspective`] over the steps of the first `len` lanes. The weights
/// are replaced in the first `len` lanes only: they are the inputs, and
/// lanes past the span that took their own results as inputs span after
/// span could drift into subnormal numbers, which are slow on some CPUs.
///
/// # Safety
/// The CPU has AVX-512 F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn perspective_avx512(l1: &mut Lane, l2: &mut Lane, inv_w: &mut Lane, q: [f64; 3], len: usize) {
    let one = _mm512_set1_pd(1.0);
    let q = q.map(|q| _mm512_set1_pd(q));
    for i in step_starts(padded(len)) {
        // The step's lanes within the span.
        let within: __mmask8 = if len - i >= PAD { 0xFF } else { (1u8 << (len - i)) - 1 };
        // SAFETY: i + PAD ≤ SPAN_MAX, the length of every array.
        unsafe {
            let a = _mm512_loadu_pd(l1.as_ptr().add(i));
            let b = _mm512_loadu_pd(l2.as_ptr().add(i));
            let t0 = _mm512_mul_pd(_mm512_sub_pd(_mm512_sub_pd(one, a), b), q[0]);
            let t1 = _mm512_mul_pd(a, q[1]);
            let t2 = _mm512_mul_pd(b, q[2]);
            let sum = _mm512_add_pd(_mm512_add_pd(t0, t1), t2);
            let inv = _mm512_div_pd(one, sum);
            _mm512_storeu_pd(inv_w.as_mut_ptr().add(i), sum);
            _mm512_mask_storeu_pd(l1.as_mut_ptr().add(i), within, _mm512_mul_pd(t1, inv));
            _mm512_mask_storeu_pd(l2.as_mut_ptr().add(i), within, _mm512_mul_pd(t2, inv));
        }
    }
}

/// [`plane`] over the first `n` lanes.
///
/// # Safety
/// The CPU has AVX-512 F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn plane_avx512(out: &mut Lane, l1: &Lane, l2: &Lane, [a0, d1, d2]: [f64; 3], n: usize) {
    let (a0, d1, d2) = (_mm512_set1_pd(a0), _mm512_set1_pd(d1), _mm512_set1_pd(d2));
    for i in step_starts(n) {
        // SAFETY: i + PAD ≤ SPAN_MAX, the length of every array.
        unsafe {
            let b1 = _mm512_loadu_pd(l1.as_ptr().add(i));
            let b2 = _mm512_loadu_pd(l2.as_ptr().add(i));
            let v = _mm512_add_pd(_mm512_add_pd(a0, _mm512_mul_pd(b1, d1)), _mm512_mul_pd(b2, d2));
            _mm512_storeu_pd(out.as_mut_ptr().add(i), v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;


    /// Lanes of awkward values: fractions, large and tiny magnitudes,
    /// signed zeros.
    fn lane(seed: u64) -> Lane {
        let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        std::array::from_fn(|i| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let f = (x >> 11) as f64 / (1u64 << 53) as f64;
            match i % 5 {
                0 => f,
                1 => 1.0 - f,
                2 => f * 1e6 - 5e5,
                3 => -0.0,
                _ => f * 1e-3,
            }
        })
    }

    /// The first `len` lanes of two results, bit for bit.
    fn same(a: &Lane, b: &Lane, len: usize) -> bool {
        a[..len].iter().zip(&b[..len]).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    /// The lanes of `a` from `from` on are those of `before`: past the
    /// last step, nothing is written.
    fn untouched(a: &Lane, before: &Lane, from: usize) -> bool {
        a[from..].iter().zip(&before[from..]).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    #[test]
    fn stepped_and_plain_edge_weights_agree_at_every_length() {
        if !crate::cpu::runs_avx512() {
            return;
        }
        for len in 0..=SPAN_MAX {
            let (mut a, mut b) = (lane(1), lane(1));
            edge_weights::<true>(-12_345.0, 677.0, 1.0 / 98_765.0, len, &mut a);
            edge_weights::<false>(-12_345.0, 677.0, 1.0 / 98_765.0, len, &mut b);
            assert!(same(&a, &b, len), "len {len}");
            assert!(untouched(&a, &lane(1), padded(len)), "len {len}");
        }
    }

    #[test]
    fn stepped_and_plain_perspective_weights_agree_at_every_length() {
        if !crate::cpu::runs_avx512() {
            return;
        }
        let q = [0.37, 1.9, 0.0625];
        for len in 0..=SPAN_MAX {
            let (mut a1, mut a2, mut aw) = (lane(2), lane(3), lane(4));
            let (mut b1, mut b2, mut bw) = (a1, a2, aw);
            perspective::<true>(&mut a1, &mut a2, &mut aw, q, len);
            perspective::<false>(&mut b1, &mut b2, &mut bw, q, len);
            assert!(same(&a1, &b1, len) && same(&a2, &b2, len) && same(&aw, &bw, len), "len {len}");
            // The weights change within the span only, 1/w on to the
            // last step's end.
            assert!(untouched(&a1, &lane(2), len) && untouched(&a2, &lane(3), len) && untouched(&aw, &lane(4), padded(len)), "len {len}");
        }
    }

    #[test]
    fn stepped_and_plain_planes_agree_at_every_length() {
        if !crate::cpu::runs_avx512() {
            return;
        }
        let (l1, l2) = (lane(5), lane(6));
        for len in 0..=SPAN_MAX {
            let (mut a, mut b) = (lane(7), lane(7));
            plane::<true>(&mut a, &l1, &l2, [0.25, -3.5, 1e-7], len);
            plane::<false>(&mut b, &l1, &l2, [0.25, -3.5, 1e-7], len);
            assert!(same(&a, &b, len), "len {len}");
            assert!(untouched(&a, &lane(7), padded(len)), "len {len}");
        }
    }
}
