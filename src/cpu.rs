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
    static WIDE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *WIDE.get_or_init(|| {
        let allowed = std::env::var_os("SOFTGL_SIMD").is_none_or(|v| v != "0");
        allowed && has_avx2()
    })
}

#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    std::is_x86_feature_detected!("avx2")
}

#[cfg(not(target_arch = "x86_64"))]
fn has_avx2() -> bool {
    false
}

/// Defines a free function whose body is compiled twice, for the baseline
/// and (on x86-64) with AVX2, and that runs the AVX2 copy when [`wide`]
/// says so. The body is inlined into both copies, with whatever it calls
/// that is itself inlined; const generic parameters are passed through.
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
        $vis fn $name $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            fn body $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? $body

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            unsafe fn avx2 $(<$(const $g: $gt),*>)? ($($arg: $ty),*) $(-> $ret)? {
                body $(::<$($g),*>)? ($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            if $crate::cpu::wide() {
                // SAFETY: `wide` found AVX2 on this CPU.
                return unsafe { avx2 $(::<$($g),*>)? ($($arg),*) };
            }
            body $(::<$($g),*>)? ($($arg),*)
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
