//! Runtime CPU dispatch for the hot span loops.
//!
//! The library is built for the baseline of its target (x86-64: SSE2), so
//! it runs on any CPU. A few span loops, the ones a frame spends most of
//! its time in, are compiled a second time with AVX2 and chosen at run
//! time where the CPU has it ([`wide`]); [`multiversioned!`] writes both
//! copies from one body.
//!
//! Both copies run the same IEEE operations in the same order (no fused
//! multiply-add: Rust never contracts `a * b + c`), so the wider
//! registers change how many lanes an instruction carries, never a
//! result: output is bit-identical on every CPU. `SOFTGL_SIMD=0` keeps
//! every loop on the baseline copy; a test renders every C program both
//! ways and compares the bytes.

/// Whether the AVX2 copies run: the CPU has AVX2 and `SOFTGL_SIMD` is not
/// `0` (read once).
#[inline]
pub fn wide() -> bool {
    // 0: not yet known; 1: baseline; 2: AVX2. Asked at every span of
    // every hot loop, so the known answer is one relaxed load (deciding
    // twice, on two threads at once, gives the same answer).
    use std::sync::atomic::{AtomicU8, Ordering::Relaxed};
    static WIDE: AtomicU8 = AtomicU8::new(0);
    match WIDE.load(Relaxed) {
        0 => {
            let wide = decide_wide();
            WIDE.store(if wide { 2 } else { 1 }, Relaxed);
            wide
        }
        known => known == 2,
    }
}

/// [`wide`]'s answer, worked out once: kept out of line so that the
/// dispatchers it is inlined into stay a load and a jump.
#[cold]
#[inline(never)]
fn decide_wide() -> bool {
    let allowed = std::env::var_os("SOFTGL_SIMD").is_none_or(|v| v != "0");
    allowed && has_avx2()
}

/// AVX2 usable: the CPU has AVX and AVX2 and the system saves the YMM
/// registers (XCR0 bits 1 and 2). Asked with two `cpuid`s, not the full
/// feature census `is_x86_feature_detected!` takes on first use: under a
/// hypervisor each `cpuid` traps, about 10 µs here, which a process that
/// draws one frame pays at its first span. Every CPU with AVX has leaf 7
/// (AVX implies XSAVE, whose leaf 0xD is above it), so the maximum leaf
/// need not be asked.
#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    use std::arch::x86_64::{__cpuid, __cpuid_count};
    const OSXSAVE: u32 = 1 << 27;
    const AVX: u32 = 1 << 28;
    const AVX2: u32 = 1 << 5;
    let leaf1 = __cpuid(1);
    if leaf1.ecx & OSXSAVE == 0 || leaf1.ecx & AVX == 0 {
        return false;
    }
    // SAFETY: OSXSAVE says the system enabled XGETBV.
    let xcr0 = unsafe { xcr0() };
    xcr0 & 0b110 == 0b110 && __cpuid_count(7, 0).ebx & AVX2 != 0
}

/// Extended control register 0: which register states the system saves.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "xsave")]
unsafe fn xcr0() -> u64 {
    std::arch::x86_64::_xgetbv(0)
}

#[cfg(not(target_arch = "x86_64"))]
fn has_avx2() -> bool {
    false
}

/// Defines a free function whose body is compiled twice, for the baseline
/// and (on x86-64) with AVX2, and that runs the AVX2 copy when [`wide`]
/// says so. The body is inlined into both copies, with whatever it calls
/// that is itself inlined; const generic parameters are passed through.
/// The function itself is only the choice, inlined where it is called:
/// the loops it serves run per span, and a dispatcher with a copy of the
/// body in it cost a full prologue and epilogue per call.
/// In the body, the constant `WIDE` says which copy it is (true in the
/// AVX2 one), for helpers whose best exact form differs between the two,
/// such as [`crate::numeric::floor_on`].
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
        $(#[$meta])*
        #[inline]
        $vis fn $name $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            fn body<const WIDE: bool $($(, const $g: $gt)*)?> ($($arg: $ty),*) $(-> $ret)? $body

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            #[inline(never)]
            unsafe fn avx2 $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
                body::<true $($(, $g)*)?> ($($arg),*)
            }

            #[inline(never)]
            fn baseline $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
                body::<false $($(, $g)*)?> ($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            if $crate::cpu::wide() {
                // SAFETY: `wide` found AVX2 on this CPU.
                return unsafe { avx2 $(::<$($g),*>)? ($($arg),*) };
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
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch reads nothing architecturally visible and does not
    // fault, whatever the address.
    unsafe {
        std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(p.cast());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

#[cfg(test)]
mod tests {
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_detection_agrees_with_the_standard_library() {
        assert_eq!(super::has_avx2(), std::is_x86_feature_detected!("avx2"));
    }
}
