//! Small numeric helpers for hot loops.
//!
//! The library targets baseline x86-64 (SSE2) and aarch64, where `f64::floor`
//! may be a call into libm; [`floor`] does the same in registers for every
//! value an integer conversion holds exactly, and defers to `f64::floor`
//! for the rest (huge values, infinities, NaN), so results are identical.

/// `x.floor()`, bit for bit, without a libm call and without branches.
///
/// For |x| < 2⁵², `x + c − c` with `c = ±2⁵²` of x's sign rounds x to an
/// integer exactly (the sum has a spacing of 1, the difference is exact),
/// and one step down where that went up gives the floor. Every other f64
/// (|x| ≥ 2⁵², ±∞, NaN) is its own floor. The floor has the sign of x
/// (−0.0 stays −0.0). Only selects, no jumps, so loops over it can be
/// vectorised.
#[inline(always)]
pub fn floor(x: f64) -> f64 {
    const TWO52: f64 = 4_503_599_627_370_496.0;
    let c = TWO52.copysign(x);
    let t = (x + c) - c;
    let f = if t > x { t - 1.0 } else { t };
    let f = if x.abs() < TWO52 { f } else { x };
    f.copysign(x)
}

/// `x.round()` (half-way cases away from zero), bit for bit for every
/// number, without a libm call: no x86-64 instruction rounds that way, so
/// `f64::round` is a call on every copy.
///
/// With `a = |x|` and `f = ⌊a⌋` ([`floor`]), `a − f` is exact (f = 0, or
/// `a/2 ≤ f ≤ a` for a ≥ 1) and says whether a lies half-way or more to
/// `f + 1`, which is exact below 2⁵². Every other f64 (|x| ≥ 2⁵², ±∞, NaN)
/// is its own rounding: there `f = a` and the test is false (∞ − ∞ is NaN).
/// The result has the sign of x (−0.3 gives −0.0); a NaN stays a NaN
/// (a signalling one is not made quiet, as `f64::round` makes it).
#[inline(always)]
pub fn round(x: f64) -> f64 {
    let a = x.abs();
    let f = floor(a);
    let r = if a - f >= 0.5 { f + 1.0 } else { f };
    r.copysign(x)
}

/// [`floor`] where the caller may be a wide (AVX2 or AVX-512) copy of a multiversioned
/// loop (`WIDE`, see [`crate::cpu::multiversioned`]): there `f64::floor`
/// is one SSE4.1 round instruction, which vectorises; in the baseline copy
/// it would be a libm call per element, so the branch-free form serves.
/// Both are exact, so the copies agree bit for bit.
#[inline(always)]
pub fn floor_on<const WIDE: bool>(x: f64) -> f64 {
    if WIDE {
        x.floor()
    } else {
        floor(x)
    }
}

#[cfg(test)]
mod tests {
    use super::{floor, round};

    #[test]
    fn floor_and_round_match_the_standard_ones_bit_for_bit() {
        let mut v = vec![0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 1e-300, -1e-300, 2.5, -2.5, 4.5e15, -4.5e15, 1e300, -1e300];
        // Around 2⁵² and the halves, where rounding to an integer ties.
        for k in -64i64..64 {
            let near = 4_503_599_627_370_496.0 + k as f64 * 0.5;
            v.extend([near, -near, k as f64 * 0.5, k as f64 * 0.5 + 1e-9, k as f64 * 0.5 - 1e-9]);
            v.extend([f64::from_bits(0.5f64.to_bits().wrapping_add(k as u64)), 2f64.powi(51) + k as f64 * 0.25]);
        }
        v.extend([f64::INFINITY, f64::NEG_INFINITY, f64::MAX, f64::MIN, 0.49999999999999994, -0.49999999999999994]);
        let mut s = 0x1234_5678_9abc_def0u64;
        for _ in 0..100_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            v.push(f64::from_bits(s));
            v.push((s >> 11) as f64 / 1024.0 - 4e12);
        }
        for x in v {
            assert_eq!(floor(x).to_bits(), x.floor().to_bits(), "{x:e}");
            if x.is_nan() {
                assert!(round(x).is_nan());
            } else {
                assert_eq!(round(x).to_bits(), x.round().to_bits(), "{x:e}");
            }
        }
        assert!(floor(f64::NAN).is_nan());
        assert!(round(f64::NAN).is_nan());
    }
}

/// `[f32; 4]` widened to `f64`, written out (array `map` with a closure is
/// not always inlined in hot loops).
#[inline(always)]
pub fn widen4(v: [f32; 4]) -> [f64; 4] {
    [v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64]
}

