//! The weighted sums of a span's texel taps (GL 1.5 §3.8.8, equation
//! 3.23 for LINEAR; one tap of weight 1 for NEAREST): the last step of
//! [`super::sample_fast`]'s filter on one level.
//!
//! Contract:
//!
//! * **Takes** a level's texels (stored `[f32; 4]`), and per fragment of a
//!   span four taps: each a byte offset into the level and a weight, with
//!   whether the fragment is live.
//! * **Hands on** `out[k] = w₀·τ₀ + w₁·τ₁ + w₂·τ₂ + w₃·τ₃` per channel for
//!   each live fragment, in `f64`, summed in tap order from the first
//!   product (which is the generic filter's sum from +0: see
//!   [`tap_sums`]); opaque black for the others. `AVX512`, the constant of
//!   the copy of [`crate::cpu::multiversioned!`] it is called from, takes
//!   two fragments per AVX-512 register (a pair's offsets in one load); it
//!   does the same `f64` operations in the same order on every channel, so
//!   the same bits (the test below compares both at every length). Without
//!   it, one fragment at a time.
//! * **Reads** no state. Never panics; reads only texels at the offsets
//!   given, which the caller keeps inside the level.

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;
use std::mem::MaybeUninit;

use crate::fragment::SPAN_MAX;

/// Each tap's value for the fragments of a span, written for the span's
/// first fragments (see [`tap_sums`]); indexed by tap, then fragment. On a
/// 64-byte boundary, so that a vector step of eight lanes is one cache
/// line (the weights) or half of one (the offsets).
#[repr(C, align(64))]
pub(super) struct TapLanes<T>([[MaybeUninit<T>; SPAN_MAX]; 4]);

impl<T: Copy> TapLanes<T> {
    /// Lanes nothing has written yet.
    #[inline(always)]
    pub(super) fn uninit() -> Self {
        TapLanes([[MaybeUninit::uninit(); SPAN_MAX]; 4])
    }
}

impl<T> std::ops::Index<usize> for TapLanes<T> {
    type Output = [MaybeUninit<T>; SPAN_MAX];
    #[inline(always)]
    fn index(&self, tap: usize) -> &Self::Output {
        &self.0[tap]
    }
}

impl<T> std::ops::IndexMut<usize> for TapLanes<T> {
    #[inline(always)]
    fn index_mut(&mut self, tap: usize) -> &mut Self::Output {
        &mut self.0[tap]
    }
}

/// The colour of a fragment that is not live.
const BLACK: [f64; 4] = [0.0, 0.0, 0.0, 1.0];

/// `out[k]` for each `k < n`: the sum over the four taps of
/// `weight[tap][k] · texel(offset[tap][k])`, or [`BLACK`] where `live[k]`
/// is false. The first product is the sum so far itself: the generic
/// filter adds from +0, and `+0 + x = x` for the `x ≥ +0` a weight and a
/// stored texel give.
///
/// # Safety
/// `offset` and `weight` are written for every `k < n`, and each offset
/// is that of a whole texel of the level at `texels`.
#[inline(always)]
pub(super) unsafe fn tap_sums<const AVX512: bool>(texels: *const [f32; 4], offset: &TapLanes<u32>, weight: &TapLanes<f64>, live: &[bool], out: &mut [[f64; 4]]) {
    let n = live.len().min(out.len()).min(SPAN_MAX);
    let mut k = 0;
    #[cfg(target_arch = "x86_64")]
    if AVX512 {
        // SAFETY: `AVX512` is true only in the AVX-512 copy of a
        // multiversioned function, which runs only where the CPU has
        // AVX-512 F; the caller's promise is passed on.
        k = unsafe { pair_sums_avx512(texels.cast(), offset, weight, &live[..n], &mut out[..n]) };
    }
    let base = texels.cast::<u8>();
    for k in k..n {
        // A branch, not a select: fragment by fragment, each tap is one
        // load of its four channels (a loop vectorised across fragments
        // would gather them channel by channel, which is slower).
        if !live[k] {
            out[k] = BLACK;
            continue;
        }
        // SAFETY: k < n, so both were written (the caller's promise), and
        // the offset addresses a whole texel.
        let product = |tap: usize| -> [f64; 4] {
            let (o, w) = unsafe { (offset[tap][k].assume_init(), weight[tap][k].assume_init()) };
            let t = unsafe { *base.add(o as usize).cast::<[f32; 4]>() };
            t.map(|c| w * c as f64)
        };
        let mut acc = product(0);
        for tap in 1..4 {
            let p = product(tap);
            for ch in 0..4 {
                acc[ch] += p[ch];
            }
        }
        out[k] = acc;
    }
}

/// [`tap_sums`] for the fragments of whole pairs, two to a register: each
/// tap's two offsets in one 64-bit load, its two texels converted to
/// eight `f64` lanes (the first fragment's channels low), its two
/// weights spread over their fragment's four lanes. Dead fragments are
/// summed too (their offsets are inside the level like any other) and
/// replaced by black in the store. Returns the fragments done: `n`
/// rounded down to even.
///
/// # Safety
/// The CPU has AVX-512 F; [`tap_sums`]'s promise for `n = live.len()`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn pair_sums_avx512(base: *const u8, offset: &TapLanes<u32>, weight: &TapLanes<f64>, live: &[bool], out: &mut [[f64; 4]]) -> usize {
    let n = live.len().min(out.len()).min(SPAN_MAX) & !1;
    let spread = _mm512_set_epi64(1, 1, 1, 1, 0, 0, 0, 0);
    let black = _mm512_set_pd(BLACK[3], BLACK[2], BLACK[1], BLACK[0], BLACK[3], BLACK[2], BLACK[1], BLACK[0]);
    for k in (0..n).step_by(2) {
        // SAFETY: k + 1 < n, so both fragments' taps were written, and each
        // offset is that of a whole texel; `out` has n entries.
        unsafe {
            let product = |tap: usize| {
                let pair = offset[tap].as_ptr().add(k).cast::<u64>().read_unaligned();
                let (o0, o1) = (pair as u32 as usize, (pair >> 32) as usize);
                let lo = _mm_loadu_ps(base.add(o0).cast());
                let hi = _mm_loadu_ps(base.add(o1).cast());
                let texels = _mm512_cvtps_pd(_mm256_insertf128_ps::<1>(_mm256_castps128_ps256(lo), hi));
                let w = _mm_loadu_pd(weight[tap].as_ptr().add(k).cast());
                _mm512_mul_pd(_mm512_permutexvar_pd(spread, _mm512_castpd128_pd512(w)), texels)
            };
            let mut acc = product(0);
            for tap in 1..4 {
                acc = _mm512_add_pd(acc, product(tap));
            }
            let on = (live[k] as u8 * 0x0F) | (live[k + 1] as u8 * 0xF0);
            _mm512_storeu_pd(out.as_mut_ptr().add(k).cast(), _mm512_mask_blend_pd(on, black, acc));
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A level of random texels, in `[0, 1]` as stored ones are.
    fn level(len: usize, seed: u64) -> Vec<[f32; 4]> {
        let mut x = seed | 1;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 40) as f32 / (1u64 << 24) as f32
        };
        (0..len).map(|_| [next(), next(), next(), next()]).collect()
    }

    /// The one-by-one loop's sums over the taps, and the AVX-512 pairs'
    /// where this CPU runs them (`None` elsewhere: nothing to compare).
    fn both(texels: &[[f32; 4]], taps: &[([u32; 4], [f64; 4], bool)]) -> (Vec<[f64; 4]>, Option<Vec<[f64; 4]>>) {
        let mut offset = TapLanes::<u32>::uninit();
        let mut weight = TapLanes::<f64>::uninit();
        for (k, (i, w, _)) in taps.iter().enumerate() {
            for tap in 0..4 {
                offset[tap][k].write(i[tap] % texels.len() as u32 * 16);
                weight[tap][k].write(w[tap]);
            }
        }
        let live: Vec<bool> = taps.iter().map(|t| t.2).collect();
        let mut plain = vec![[7.0; 4]; taps.len()];
        let mut wide = plain.clone();
        // SAFETY: every lane below taps.len() was written, with offsets of
        // whole texels.
        unsafe { tap_sums::<false>(texels.as_ptr(), &offset, &weight, &live, &mut plain) };
        #[cfg(target_arch = "x86_64")]
        if crate::cpu::runs_avx512() {
            // SAFETY: as above, on a CPU with AVX-512.
            unsafe { tap_sums::<true>(texels.as_ptr(), &offset, &weight, &live, &mut wide) };
            return (plain, Some(wide));
        }
        (plain, None)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// The pairs in AVX-512 registers give the one-by-one loop's bits
        /// at every length (odd ones finish one by one), live or not.
        #[test]
        fn pairs_give_the_fragment_loops_bits(seed in any::<u64>(), len in 1usize..20, taps in proptest::collection::vec((any::<[u32; 4]>(), [0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0], proptest::bool::weighted(0.8)), 1..=SPAN_MAX)) {
            let texels = level(len, seed);
            let (plain, wide) = both(&texels, &taps);
            for (k, p) in plain.iter().enumerate() {
                if let Some(w) = wide.as_ref().map(|w| w[k]) {
                    prop_assert_eq!(p.map(f64::to_bits), w.map(f64::to_bits), "fragment {} of {}", k, taps.len());
                }
                if !taps[k].2 {
                    prop_assert_eq!(*p, BLACK);
                }
            }
        }
    }

    /// A live fragment's sum is the taps' weighted texels added in order.
    #[test]
    fn a_sum_adds_the_weighted_taps_in_order() {
        let texels = level(5, 9);
        let taps = [([1, 2, 3, 4], [0.125, 0.375, 0.0625, 0.4375], true), ([0, 0, 0, 0], [1.0, 0.0, 0.0, 0.0], true), ([4, 3, 2, 1], [0.5; 4], false)];
        let (plain, wide) = both(&texels, &taps);
        for (k, (i, w, on)) in taps.iter().enumerate() {
            let mut want = if *on { [0.0; 4] } else { BLACK };
            for tap in 0..4 {
                for ch in 0..4 {
                    if *on {
                        want[ch] += w[tap] * texels[i[tap] as usize][ch] as f64;
                    }
                }
            }
            assert_eq!(plain[k], want);
            if let Some(wide) = &wide {
                assert_eq!(wide[k], want);
            }
        }
    }
}
