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
//! - [`spread`] is the slowest probe over the fastest, over every core and
//!   every probe of a run (1 for a machine that held its speed).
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

/// One probe: `(core, ms)` for each core the process may use, at most
/// `max_cores` of them, all running at once.
pub fn probe(max_cores: usize) -> Vec<(usize, f64)> {
    let cores: Vec<usize> = allowed_cores(max_cores).into_iter().take(max_cores.max(1)).collect();
    let start = std::sync::Barrier::new(cores.len());
    std::thread::scope(|scope| {
        let handles: Vec<_> = cores
            .iter()
            .map(|&core| {
                let start = &start;
                scope.spawn(move || {
                    let pinned = pin_to(core);
                    start.wait();
                    let t = Instant::now();
                    std::hint::black_box(chain(PROBE_STEPS));
                    (pinned, t.elapsed().as_secs_f64() * 1e3)
                })
            })
            .collect();
        cores
            .iter()
            .zip(handles)
            .filter_map(|(&core, h)| h.join().ok().filter(|r| r.0).map(|r| (core, r.1)))
            .collect()
    })
}

/// The slowest probe time over the fastest, over all probes and cores;
/// `None` without any.
pub fn spread(probes: &[(String, Vec<(usize, f64)>)]) -> Option<f64> {
    let times = probes.iter().flat_map(|(_, p)| p.iter().map(|c| c.1));
    let (lo, hi) = times.fold((f64::INFINITY, 0.0f64), |(lo, hi), t| (lo.min(t), hi.max(t)));
    (lo.is_finite() && lo > 0.0).then(|| hi / lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_probe_times_every_allowed_core_and_the_spread_compares_them() {
        let p = probe(64);
        assert!(!p.is_empty());
        assert!(p.iter().all(|&(_, ms)| ms > 0.0 && ms.is_finite()));
        let cores: Vec<usize> = p.iter().map(|c| c.0).collect();
        assert!(cores.windows(2).all(|w| w[0] < w[1]), "{cores:?}");
        let probes = vec![("a".to_string(), vec![(0, 10.0), (1, 12.0)]), ("b".to_string(), vec![(0, 15.0)])];
        assert_eq!(spread(&probes), Some(1.5));
        assert_eq!(spread(&[]), None);
    }

}
