//! The depth buffer test (GL 1.5 §4.1.6): the fragment's window z,
//! converted to the buffer's fixed point, against the stored value; for
//! the 8-bit path, also the alpha test (§4.1.4) and the depth test in one
//! pass over a span ([`test_span_after_alpha`]).

use super::alpha_test::Levels;
use super::{compare, DepthTest};
use crate::ffi::enums::*;
use crate::framebuffer::depth::DepthConversion;

/// Tests and (on pass, if writes are on) updates one depth value.
#[inline]
pub fn test_and_update(test: &DepthTest, z: u32, stored: &mut u32) -> bool {
    let pass = compare(test.func, z, *stored);
    if pass && test.write {
        *stored = z;
    }
    pass
}

crate::cpu::multiversioned! {
    avx512 if z.len() >= crate::cpu::WIDE_SPAN;
    /// The depth test over a span: `live[i]` becomes whether fragment `i`
    /// passes; passing values are written if writes are on. A fragment that
    /// arrives with `live[i]` false (discarded by an earlier test) stays so
    /// and leaves its depth untouched. One loop per comparison function, so
    /// the comparison is not re-dispatched per pixel, and no branch per
    /// fragment (the stored value is selected), so the loops vectorise.
    /// Returns how many fragments passed, counted in the loop: a count
    /// taken afterwards from `live` reads back, in wider loads, what the
    /// loop has just stored in narrow ones, and waits for those stores
    /// to reach the cache (a load cannot take its bytes from several
    /// stores in flight).
    pub fn test_span(test: &DepthTest, conv: &DepthConversion, z: &[f64], stored: &mut [u32], live: &mut [bool]) -> u32 {
        let w = test.write;
        match test.func {
            GL_NEVER => run(w, conv, z, stored, live, |_, _| false),
            GL_LESS => run(w, conv, z, stored, live, |a, b| a < b),
            GL_EQUAL => run(w, conv, z, stored, live, |a, b| a == b),
            GL_LEQUAL => run(w, conv, z, stored, live, |a, b| a <= b),
            GL_GREATER => run(w, conv, z, stored, live, |a, b| a > b),
            GL_NOTEQUAL => run(w, conv, z, stored, live, |a, b| a != b),
            GL_GEQUAL => run(w, conv, z, stored, live, |a, b| a >= b),
            _ => run(w, conv, z, stored, live, |_, _| true),
        }
    }
}

crate::cpu::multiversioned! {
    avx512 if z.len() >= crate::cpu::WIDE_SPAN;
    /// The alpha test (§4.1.4) at the 8-bit alphas `alpha` against
    /// `levels`, then [`test_span`] on the fragments it passes, in one
    /// pass: `live[i]` becomes whether fragment `i` passes both (what it
    /// held before is not read), and the depths of those are written if
    /// writes are on. Returns how many passed. The same as running the
    /// alpha test into `live` and then `test_span`, without the flags'
    /// round trip through memory: the test's loads of flags the alpha
    /// loop had just stored waited for those stores (about a sixth of the
    /// depth test's samples on the billboards).
    pub fn test_span_after_alpha(test: &DepthTest, conv: &DepthConversion, z: &[f64], stored: &mut [u32], alpha: &[u32], levels: Levels, live: &mut [bool]) -> u32 {
        let w = test.write;
        let alive = |a: u32, _: bool| levels.passes(a);
        match test.func {
            GL_NEVER => run_gated(w, conv, z, stored, live, alpha, alive, |_, _| false),
            GL_LESS => run_gated(w, conv, z, stored, live, alpha, alive, |a, b| a < b),
            GL_EQUAL => run_gated(w, conv, z, stored, live, alpha, alive, |a, b| a == b),
            GL_LEQUAL => run_gated(w, conv, z, stored, live, alpha, alive, |a, b| a <= b),
            GL_GREATER => run_gated(w, conv, z, stored, live, alpha, alive, |a, b| a > b),
            GL_NOTEQUAL => run_gated(w, conv, z, stored, live, alpha, alive, |a, b| a != b),
            GL_GEQUAL => run_gated(w, conv, z, stored, live, alpha, alive, |a, b| a >= b),
            _ => run_gated(w, conv, z, stored, live, alpha, alive, |_, _| true),
        }
    }
}

/// The depth test after the fragments' own flags (`live` as it arrives).
#[inline(always)]
fn run(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], live: &mut [bool], pass: impl Fn(u32, u32) -> bool) -> u32 {
    // `z` as the gate's lanes: read by no one (the loads go unused).
    run_gated(write, conv, z, stored, live, z, |_, l| l, pass)
}

/// The depth test of the fragments `alive` admits, from each one's
/// `gate` lane and incoming flag.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn run_gated<G: Copy>(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], live: &mut [bool], gate: &[G], alive: impl Fn(G, bool) -> bool, pass: impl Fn(u32, u32) -> bool) -> u32 {
    // The conversion's width decided once per span, not per lane.
    if conv.narrow() {
        run_as::<true, G>(write, conv, z, stored, live, gate, alive, pass)
    } else {
        run_as::<false, G>(write, conv, z, stored, live, gate, alive, pass)
    }
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn run_as<const NARROW: bool, G: Copy>(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], live: &mut [bool], gate: &[G], alive: impl Fn(G, bool) -> bool, pass: impl Fn(u32, u32) -> bool) -> u32 {
    let mut passed = 0;
    for (((&zi, s), l), &g) in z.iter().zip(stored.iter_mut()).zip(live.iter_mut()).zip(gate) {
        let v = conv.convert_as::<NARROW>(zi);
        // `&`, not `&&`: both sides are cheap and read anyway, and without
        // the short circuit the loop vectorises.
        let p = alive(g, *l) & pass(v, *s);
        *s = if p & write { v } else { *s };
        *l = p;
        passed += p as u32;
    }
    passed
}

crate::cpu::multiversioned! {
    avx512 if z.len() >= crate::cpu::WIDE_SPAN;
    /// [`test_span`] for a span whose every fragment is alive and has the
    /// colour `word`, fused with the colour store: each passing fragment
    /// writes `word` to its 4-byte pixel of `pixels` in the same pass over
    /// the span (the 8-bit path's flat depth-tested fill). Returns how many
    /// passed.
    pub fn test_span_and_fill(test: &DepthTest, conv: &DepthConversion, z: &[f64], stored: &mut [u32], pixels: &mut [u8], word: u32) -> u32 {
        let w = test.write;
        match test.func {
            GL_NEVER => 0,
            GL_LESS => fill(w, conv, z, stored, pixels, word, |a, b| a < b),
            GL_EQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a == b),
            GL_LEQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a <= b),
            GL_GREATER => fill(w, conv, z, stored, pixels, word, |a, b| a > b),
            GL_NOTEQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a != b),
            GL_GEQUAL => fill(w, conv, z, stored, pixels, word, |a, b| a >= b),
            _ => fill(w, conv, z, stored, pixels, word, |_, _| true),
        }
    }
}

#[inline(always)]
fn fill(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], pixels: &mut [u8], word: u32, pass: impl Fn(u32, u32) -> bool) -> u32 {
    if conv.narrow() {
        fill_as::<true>(write, conv, z, stored, pixels, word, pass)
    } else {
        fill_as::<false>(write, conv, z, stored, pixels, word, pass)
    }
}

#[inline(always)]
fn fill_as<const NARROW: bool>(write: bool, conv: &DepthConversion, z: &[f64], stored: &mut [u32], pixels: &mut [u8], word: u32, pass: impl Fn(u32, u32) -> bool) -> u32 {
    let mut passed = 0;
    for ((&zi, s), px) in z.iter().zip(stored.iter_mut()).zip(pixels.chunks_exact_mut(4)) {
        let v = conv.convert_as::<NARROW>(zi);
        let p = pass(v, *s);
        *s = if p & write { v } else { *s };
        let old = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        px.copy_from_slice(&(if p { word } else { old }).to_le_bytes());
        passed += p as u32;
    }
    passed
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::DepthBuffer;
    use proptest::prelude::*;

    proptest! {
        /// What `test_span` returns is the number of flags it leaves true,
        /// and each flag, stored value and write is `test_and_update`'s for
        /// that fragment, for every function, write mask, buffer width
        /// (both conversions) and span length, in the copies this CPU runs
        /// for short and for long spans.
        #[test]
        fn the_span_test_counts_its_passes_and_is_the_fragment_test(
            func in 0usize..8, write in any::<bool>(), bits in prop::sample::select(vec![16u32, 24, 32]),
            frags in proptest::collection::vec((prop::sample::select(vec![0.0, 0.25, 0.5, 1.0, -1.0, 2.0, f64::NAN]), -0.1f64..1.1, any::<bool>(), any::<u32>()), 1..64),
        ) {
            let funcs = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS];
            let test = DepthTest { func: funcs[func], write };
            let conv = DepthBuffer::new(bits, 1, 1).to_fixed_fn();
            let max = if bits == 32 { u32::MAX } else { (1u32 << bits) - 1 };
            // Some z exactly at a picked value, so that equal depths occur.
            let z: Vec<f64> = frags.iter().map(|&(pick, z, exact, _)| if exact { pick } else { z }).collect();
            let mut stored: Vec<u32> = frags.iter().zip(&z).map(|(&(_, _, exact, s), &z)| if exact { conv.convert(z) } else { s % max.saturating_add(1).max(1) }).collect();
            let mut live: Vec<bool> = frags.iter().map(|f| f.3 % 5 != 0).collect();
            let (mut want_stored, mut want_live) = (stored.clone(), live.clone());
            for i in 0..z.len() {
                want_live[i] = want_live[i] && test_and_update(&test, conv.convert(z[i]), &mut want_stored[i]);
            }
            let passed = test_span(&test, &conv, &z, &mut stored, &mut live);
            prop_assert_eq!(&live, &want_live);
            prop_assert_eq!(&stored, &want_stored);
            prop_assert_eq!(passed as usize, live.iter().filter(|&&l| l).count());
        }

        /// The fused alpha and depth test leaves the flags, stored values
        /// and count of the alpha test into the flags followed by
        /// `test_span`, for every alpha function and reference, depth
        /// function, write mask and buffer width, whatever the flags held.
        #[test]
        fn the_fused_alpha_and_depth_test_is_the_alpha_test_then_the_depth_test(
            alpha_func in 0usize..8, reference in 0.0f64..=1.0, func in 0usize..8, write in any::<bool>(), bits in prop::sample::select(vec![16u32, 24, 32]),
            frags in proptest::collection::vec((0u32..256, -0.1f64..1.1, any::<u32>(), any::<bool>()), 1..64),
        ) {
            let funcs = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS];
            let levels = Levels::new(funcs[alpha_func], reference);
            let test = DepthTest { func: funcs[func], write };
            let conv = DepthBuffer::new(bits, 1, 1).to_fixed_fn();
            let max = if bits == 32 { u32::MAX } else { (1u32 << bits) - 1 };
            let alpha: Vec<u32> = frags.iter().map(|f| f.0).collect();
            let z: Vec<f64> = frags.iter().map(|f| f.1).collect();
            // Half the stored values at the fragment's own depth.
            let mut stored: Vec<u32> = frags.iter().map(|f| if f.2 % 2 == 0 { conv.convert(f.1) } else { f.2 % max.saturating_add(1).max(1) }).collect();
            let (mut want_stored, mut want_live): (Vec<u32>, Vec<bool>) = (stored.clone(), alpha.iter().map(|&a| levels.passes(a)).collect());
            let want_passed = test_span(&test, &conv, &z, &mut want_stored, &mut want_live);
            let mut live: Vec<bool> = frags.iter().map(|f| f.3).collect();
            let passed = test_span_after_alpha(&test, &conv, &z, &mut stored, &alpha, levels, &mut live);
            prop_assert_eq!(&live, &want_live);
            prop_assert_eq!(&stored, &want_stored);
            prop_assert_eq!(passed, want_passed);
        }
    }
}
