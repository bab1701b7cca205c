//! How steady the machine's cores were during a `softgl-bench` run.
//!
//! Contract:
//! - [`probe`] runs one fixed piece of integer work ([`PROBE_STEPS`]
//!   dependent shift-xor-multiplies) on every core the process may use, all at
//!   once, one thread pinned to each core, and returns each core's time in
//!   milliseconds. The work touches no memory, so its time is the core's
//!   speed alone: on a machine whose cores keep their speed every probe of
//!   a run gives the same times, while on a shared host (a virtual machine
//!   whose cores its host lends elsewhere) or under frequency changes they
//!   spread, and the speed ratios measured between them are less sure.
//!   Then each core writes memory of its own with `memset`, all at once:
//!   a host whose memory other machines share slows that pass, not the
//!   integer work.
//! - [`spread`] is the slowest over the fastest of each measure, over
//!   every core and every probe of a run (1 for a machine that held its
//!   speed).
//!
//! The benchmark probes before its first round, after each round of the
//! main table and at its end; nothing here judges a run, the report shows
//! the times.

use std::time::Instant;

/// The dependent steps of one probe: about 25 ms on a core of 3–4 GHz
/// (four to five cycles a step).
pub const PROBE_STEPS: u64 = 20_000_000;

/// The cores this process may run on, ascending (the first `fallback`
/// numbers when the affinity mask cannot be read).
fn allowed_cores(fallback: usize) -> Vec<usize> {
    // SAFETY: a zeroed cpu_set_t is a valid empty set, and
    // sched_getaffinity writes at most its size into it.
    unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        if libc::sched_getaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &mut set) == 0 {
            let cores: Vec<usize> = (0..libc::CPU_SETSIZE as usize).filter(|&c| libc::CPU_ISSET(c, &set)).collect();
            if !cores.is_empty() {
                return cores;
            }
        }
    }
    (0..fallback.max(1)).collect()
}

/// Pins the calling thread to `core`; false where the system refuses.
fn pin_to(core: usize) -> bool {
    // SAFETY: the set is a valid cpu_set_t with one core in it, and
    // sched_setaffinity(0, …) changes only the calling thread.
    unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        libc::CPU_SET(core, &mut set);
        libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &set) == 0
    }
}

/// The probe's work: a chain of `steps` shift-xor-multiplies, each needing
/// the one before (so no two overlap, and, not being affine, no closed
/// form lets the compiler skip them), returned so that it is not dropped.
fn chain(steps: u64) -> u64 {
    let mut x = std::hint::black_box(0x9E37_79B9_7F4A_7C15u64);
    for _ in 0..steps {
        x = (x ^ (x >> 31)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    }
    x
}

/// Bytes each core writes in a probe's memory pass, on up to eight cores
/// ([`probe_bytes`]): more than the last-level caches of the machines
/// measured, so that it reaches memory.
pub const PROBE_BYTES: usize = 64 << 20;

/// Bytes all cores write together at most in a memory pass, so that a
/// machine of many cores does not hold gigabytes for a probe.
const PROBE_TOTAL_BYTES: usize = 512 << 20;

/// The bytes each of `cores` cores writes in a memory pass:
/// [`PROBE_BYTES`], or less on many cores, down to 8 MiB.
pub fn probe_bytes(cores: usize) -> usize {
    (PROBE_TOTAL_BYTES / cores.max(1)).clamp(8 << 20, PROBE_BYTES)
}

/// One core's part of a probe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoreProbe {
    pub core: usize,
    /// The integer work's time, in milliseconds.
    pub alu_ms: f64,
    /// One pass of `memset` over [`probe_bytes`], every core at once, in
    /// GB/s.
    pub memset_gbs: f64,
}

/// One probe of each core the process may use (at most `max_cores` of
/// them), all at once: first the integer work, then, together again, one
/// pass of `memset` over memory of its own (touched beforehand, so that
/// the pass writes and does not fault).
pub fn probe(max_cores: usize) -> Vec<CoreProbe> {
    let cores: Vec<usize> = allowed_cores(max_cores).into_iter().take(max_cores.max(1)).collect();
    let start = std::sync::Barrier::new(cores.len());
    let bytes = probe_bytes(cores.len());
    std::thread::scope(|scope| {
        let handles: Vec<_> = cores
            .iter()
            .map(|&core| {
                let start = &start;
                scope.spawn(move || {
                    let pinned = pin_to(core);
                    let mut memory = vec![1u8; bytes];
                    start.wait();
                    let t = Instant::now();
                    std::hint::black_box(chain(PROBE_STEPS));
                    let alu_ms = t.elapsed().as_secs_f64() * 1e3;
                    start.wait();
                    let t = Instant::now();
                    memory.fill(2);
                    std::hint::black_box(&mut memory);
                    let memset_gbs = bytes as f64 / t.elapsed().as_secs_f64() / 1e9;
                    pinned.then_some(CoreProbe { core, alu_ms, memset_gbs })
                })
            })
            .collect();
        handles.into_iter().filter_map(|h| h.join().ok().flatten()).collect()
    })
}

/// The slowest over the fastest, over all probes and cores, of the integer
/// work's time and of the memory pass's rate: `(alu, memset)`, each 1 for
/// a machine that held its speed; `None` without any probe.
pub fn spread(probes: &[(String, Vec<CoreProbe>)]) -> Option<(f64, f64)> {
    let range = |v: &mut dyn Iterator<Item = f64>| v.fold((f64::INFINITY, 0.0f64), |(lo, hi), t| (lo.min(t), hi.max(t)));
    let (alu_lo, alu_hi) = range(&mut probes.iter().flat_map(|(_, p)| p.iter().map(|c| c.alu_ms)));
    let (mem_lo, mem_hi) = range(&mut probes.iter().flat_map(|(_, p)| p.iter().map(|c| c.memset_gbs)));
    (alu_lo.is_finite() && alu_lo > 0.0 && mem_lo > 0.0).then(|| (alu_hi / alu_lo, mem_hi / mem_lo))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_probe_times_every_allowed_core_and_the_spread_compares_them() {
        let p = probe(64);
        assert!(!p.is_empty());
        assert!(p.iter().all(|c| c.alu_ms > 0.0 && c.alu_ms.is_finite() && c.memset_gbs > 0.0 && c.memset_gbs.is_finite()));
        let cores: Vec<usize> = p.iter().map(|c| c.core).collect();
        assert!(cores.windows(2).all(|w| w[0] < w[1]), "{cores:?}");
        let c = |core, alu_ms, memset_gbs| CoreProbe { core, alu_ms, memset_gbs };
        let probes = vec![("a".to_string(), vec![c(0, 10.0, 20.0), c(1, 12.0, 30.0)]), ("b".to_string(), vec![c(0, 15.0, 24.0)])];
        assert_eq!(spread(&probes), Some((1.5, 1.5)));
        assert_eq!(spread(&[]), None);
        assert_eq!((probe_bytes(2), probe_bytes(64), probe_bytes(1000)), (64 << 20, 8 << 20, 8 << 20));
    }
}
