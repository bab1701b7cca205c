//! Runtime CPU dispatch for the hot span loops.
//!
//! The library is built for the baseline of its target (x86-64: SSE2), so
//! it runs on any CPU. A few span loops, the ones a frame spends most of
//! its time in, are compiled twice more, with AVX2 and with AVX-512
//! (F, DQ, BW and VL, the set every AVX-512 CPU has), and the widest copy
//! the CPU runs is chosen at run time ([`simd`]); [`multiversioned!`]
//! writes the three copies from one body.
//!
//! Every copy runs the same IEEE operations in the same order (no fused
//! multiply-add: Rust never contracts `a * b + c`), so the wider
//! registers change how many lanes an instruction carries, never a
//! result: output is bit-identical on every CPU. `SOFTGL_SIMD=0` keeps
//! every loop on the baseline copy and `SOFTGL_SIMD=avx2` on the AVX2
//! one at most; a test renders every C program each way and compares
//! the bytes.

/// The copies of the span loops, narrowest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Simd {
    /// The target's baseline (x86-64: SSE2).
    Baseline = 1,
    /// AVX2 (with AVX).
    Avx2 = 2,
    /// AVX-512 F, DQ, BW and VL (with AVX2).
    Avx512 = 3,
}

/// Fragments a span has at least for the per-span loops that primitives
/// of any size reach (attribute interpolation, the depth test, the 8-bit
/// fragment operations) to run their AVX-512 copy: below it their AVX2
/// one. Every copy gives the same bytes; this is speed alone.
pub const WIDE_SPAN: usize = 16;

/// Which copy the span loops run, once decided: 0 before, else a [`Simd`].
static SIMD: std::sync::atomic::AtomicU8 = std::sync::atomic::AtomicU8::new(0);

/// Whether this CPU runs the AVX-512 copies of multiversioned functions:
/// the tests of forms that only those copies take skip elsewhere.
#[cfg(test)]
pub(crate) fn runs_avx512() -> bool {
    simd() == Simd::Avx512
}

/// The copy the span loops run: the widest the CPU has, capped by
/// `SOFTGL_SIMD` (`0`: baseline; `avx2`: AVX2 at most), decided once
/// (deciding twice, on two threads at once, gives the same answer).
pub fn simd() -> Simd {
    known_simd().unwrap_or_else(|| {
        let simd = decide_simd();
        SIMD.store(simd as u8, std::sync::atomic::Ordering::Relaxed);
        simd
    })
}

/// [`simd`] once decided, else `None`: one relaxed load, which the
/// dispatchers of [`multiversioned!`] make at every span of every hot
/// loop. They leave the first decision to [`simd`] in a cold function, so
/// that each choice of copy is a jump that keeps the arguments where
/// they are.
#[inline(always)]
pub fn known_simd() -> Option<Simd> {
    match SIMD.load(std::sync::atomic::Ordering::Relaxed) {
        0 => None,
        3 => Some(Simd::Avx512),
        2 => Some(Simd::Avx2),
        _ => Some(Simd::Baseline),
    }
}

/// [`simd`]'s answer, worked out.
#[cold]
#[inline(never)]
fn decide_simd() -> Simd {
    let cap = match std::env::var_os("SOFTGL_SIMD") {
        Some(v) if v == "0" => Simd::Baseline,
        Some(v) if v.eq_ignore_ascii_case("avx2") => Simd::Avx2,
        _ => Simd::Avx512,
    };
    cap.min(cpu_simd())
}

/// The widest copy this CPU runs, asked with three `cpuid`s and `xgetbv`,
/// not the full feature census `is_x86_feature_detected!` takes on first
/// use: under a hypervisor each `cpuid` traps, about 10 µs here, which a
/// process that draws one frame pays at its first span. AVX2 needs AVX
/// and AVX2 and a system that saves the YMM registers (XCR0 bits 1 and
/// 2); AVX-512 also the four subsets and the opmask and ZMM state (XCR0
/// bits 5 to 7). Every CPU with AVX has leaf 7 (AVX implies XSAVE, whose
/// leaf 0xD is above it), so the maximum leaf need not be asked.
#[cfg(target_arch = "x86_64")]
fn cpu_simd() -> Simd {
    use std::arch::x86_64::{__cpuid, __cpuid_count};
    const OSXSAVE: u32 = 1 << 27;
    const AVX: u32 = 1 << 28;
    const AVX2: u32 = 1 << 5;
    // F, DQ, BW, VL.
    const AVX512: u32 = (1 << 16) | (1 << 17) | (1 << 30) | (1 << 31);
    let leaf1 = __cpuid(1);
    if leaf1.ecx & OSXSAVE == 0 || leaf1.ecx & AVX == 0 {
        return Simd::Baseline;
    }
    // SAFETY: OSXSAVE says the system enabled XGETBV.
    let xcr0 = unsafe { xcr0() };
    let leaf7 = __cpuid_count(7, 0).ebx;
    if xcr0 & 0b110 != 0b110 || leaf7 & AVX2 == 0 {
        Simd::Baseline
    } else if xcr0 & 0b1110_0000 == 0b1110_0000 && leaf7 & AVX512 == AVX512 {
        Simd::Avx512
    } else {
        Simd::Avx2
    }
}

/// Extended control register 0: which register states the system saves.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "xsave")]
unsafe fn xcr0() -> u64 {
    std::arch::x86_64::_xgetbv(0)
}

#[cfg(not(target_arch = "x86_64"))]
fn cpu_simd() -> Simd {
    Simd::Baseline
}

/// Defines a free function whose body is compiled three times, for the
/// baseline and (on x86-64) with AVX2 and with AVX-512, and that runs the
/// copy [`simd`] names. The body is inlined into both copies, with whatever it calls
/// that is itself inlined; const generic parameters are passed through.
/// The function itself is only the choice, inlined where it is called:
/// the loops it serves run per span, and a dispatcher with a copy of the
/// body in it cost a full prologue and epilogue per call.
/// In the body, the constant `WIDE` says whether it is a wide copy (true
/// in the AVX2 and AVX-512 ones, which have SSE4.1's rounding), for helpers whose best exact form differs between the two,
/// such as [`crate::numeric::floor_on`]; the constant `AVX512` whether it
/// is the AVX-512 copy, for helpers written with its intrinsics (masked
/// loads and stores, [`crate::fragment::runs`]), which the other copies
/// leave out.
///
/// Written `multiversioned! { avx512 if COND; fn ... }`, the AVX-512 copy
/// runs only where COND (an expression of the arguments) holds, the AVX2
/// one otherwise: for loops over spans that are often only a few
/// fragments long, where the wider loops' set-up does not pay
/// ([`WIDE_SPAN`]).
///
/// ```ignore
/// multiversioned! {
///     pub fn add_lanes<const N: usize>(a: &mut [f64], b: &[f64]) {
///         for (x, y) in a.iter_mut().zip(b) { *x += y; }
///     }
/// }
/// ```
macro_rules! multiversioned {
    (
        $(#[$meta:meta])*
        $vis:vis fn $name:ident $(<$(const $g:ident: $gt:ty),* $(,)?>)? ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $body:block
    ) => {
        $crate::cpu::multiversioned! {
            avx512 if true;
            $(#[$meta])*
            $vis fn $name $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? $body
        }
    };
    (
        avx512 if $wide:expr;
        $(#[$meta:meta])*
        $vis:vis fn $name:ident $(<$(const $g:ident: $gt:ty),* $(,)?>)? ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $body:block
    ) => {
        $(#[$meta])*
        #[inline]
        $vis fn $name $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            fn body<const WIDE: bool, const AVX512: bool $($(, const $g: $gt)*)?> ($($arg: $ty),*) $(-> $ret)? $body

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            #[inline(never)]
            unsafe fn avx2 $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
                body::<true, false $($(, $g)*)?> ($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,avx512f,avx512dq,avx512bw,avx512vl")]
            #[inline(never)]
            unsafe fn avx512 $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
                body::<true, true $($(, $g)*)?> ($($arg),*)
            }

            #[inline(never)]
            fn baseline $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
                body::<false, false $($(, $g)*)?> ($($arg),*)
            }

            /// The first call: decides the copy, then runs it.
            #[cold]
            #[inline(never)]
            fn first $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
                $crate::cpu::simd();
                $name $(::<$($g),*>)? ($($arg),*)
            }

            match $crate::cpu::known_simd() {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `simd` found AVX-512 F, DQ, BW and VL on this CPU.
                Some($crate::cpu::Simd::Avx512) if $wide => return unsafe { avx512 $(::<$($g),*>)? ($($arg),*) },
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `simd` found AVX2 (or AVX-512, which implies it) on this CPU.
                Some($crate::cpu::Simd::Avx2 | $crate::cpu::Simd::Avx512) => return unsafe { avx2 $(::<$($g),*>)? ($($arg),*) },
                None => return first $(::<$($g),*>)? ($($arg),*),
                _ => {}
            }
            baseline $(::<$($g),*>)? ($($arg),*)
        }
    };
}
pub(crate) use multiversioned;

/// Asks the CPU to bring the cache line holding `p` closer (a hint: it
/// changes no value, and an address it cannot read is ignored, never
/// faulted on).
#[inline(always)]
pub fn prefetch<T>(p: *const T) {
    prefetch_to::<TO_L1, T>(p);
}

/// [`prefetch`] into the second-level cache, not the first: for more
/// memory than that holds.
#[inline(always)]
pub fn prefetch_l2<T>(p: *const T) {
    prefetch_to::<TO_L2, T>(p);
}

/// The prefetch hints `_MM_HINT_T0` and `_MM_HINT_T1`.
const TO_L1: i32 = 3;
const TO_L2: i32 = 2;

/// The prefetch instruction with hint `HINT` (none off x86-64).
#[inline(always)]
fn prefetch_to<const HINT: i32, T>(p: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch reads nothing architecturally visible and does not
    // fault, whatever the address.
    unsafe {
        std::arch::x86_64::_mm_prefetch::<HINT>(p.cast());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn prefetch_hints_are_the_intrinsics() {
        assert_eq!((super::TO_L1, super::TO_L2), (std::arch::x86_64::_MM_HINT_T0, std::arch::x86_64::_MM_HINT_T1));
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn simd_detection_agrees_with_the_standard_library() {
        use super::Simd;
        let avx512 = std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512dq")
            && std::is_x86_feature_detected!("avx512bw")
            && std::is_x86_feature_detected!("avx512vl");
        let want = if !std::is_x86_feature_detected!("avx2") {
            Simd::Baseline
        } else if avx512 {
            Simd::Avx512
        } else {
            Simd::Avx2
        };
        assert_eq!(super::cpu_simd(), want);
    }
}
