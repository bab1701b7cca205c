//! `cargo run --release --bin softgl-bench [-- --quick]`: run time against
//! error, softgl side by side with Mesa's libOSMesa.
//!
//! Builds `libsoftgl.so` for this binary's profile, compiles every
//! `c-tests/bench/*.c` scene against softgl and (where `pkg-config osmesa`
//! finds it) against Mesa, and runs them as separate processes, the
//! implementations alternating (A B C … A B C …) over several rounds so that
//! a noisy machine slows all of them alike. Each scene program times its own
//! frames (`c-tests/bench/bench.h`); this binary takes the median over all
//! timed frames of all rounds, compares each implementation's last frame
//! with the reference image, reads each process's peak memory from `wait4`,
//! and writes the tables as Markdown to stdout and `out/bench/report.md`,
//! the plot to `out/bench/runtime_vs_error.png` and the images it compared
//! to `out/bench/images/`. Progress goes to stderr.
//!
//! Options: `--quick` (smaller and fewer: under a minute, for trying it
//! out), `--rounds N`, `--only SCENE[,SCENE…]` (file stems), `--no-sweeps`.
//! No timing here is a test: nothing fails because something is slow.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use softgl_tools::bench::{self, sig3, ImageErrors, ProgramOutput, Table};
use softgl_tools::cprog::{self, Link};
use softgl_tools::images::{self, RgbaImage};
use softgl_tools::steadiness;

/// Scenes of the benchmark that need what softgl does not have yet: file
/// stem, title, what is missing. A scene becomes available by adding its
/// `c-tests/bench/<stem>.c`; this list is then ignored for it.
const PLANNED: &[(&str, &str, &str)] = &[];

/// The order of the tables; scenes not named here follow by file name.
const ORDER: &[&str] = &[
    "clear",
    "flat_fill",
    "depth_fill",
    "blend_fill",
    "textured_fill",
    "triangles_arrays",
    "triangles_immediate",
    "triangles_vbo",
    "triangles_list",
    "dot3_bump",
    "lecture_blend",
    "billboard",
    "mesh_colour",
    "lit_mesh",
    "mipmap_plane",
    "objects",
];

/// Scenes timed against resolution, and the one timed against triangle count.
const RESOLUTION_SCENES: &[&str] = &["flat_fill", "triangles_arrays"];
const COUNT_SCENE: &str = "triangles_arrays";
/// The one-shot process: this scene at this size, one frame, read back.
const ONE_SHOT_SCENE: &str = "lecture_blend";
const ONE_SHOT_SIZE: (u32, u32) = (768, 256);

struct Config {
    quick: bool,
    size: u32,
    rounds: usize,
    frames: u32,
    warmup: u32,
    slow_frames: u32,
    slow_warmup: u32,
    /// Seconds of softpipe run time per scene after which its later rounds
    /// are skipped.
    slow_cap_s: f64,
    reference_frames: u32,
    sweep_sizes: Vec<u32>,
    sweep_counts: Vec<u64>,
    sweep_frames: u32,
    sweep_warmup: u32,
    one_shot_runs: usize,
    bandwidth_mib: usize,
    only: Option<BTreeSet<String>>,
    sweeps: bool,
}

impl Config {
    fn from_args() -> Result<Config, String> {
        let args: Vec<String> = std::env::args().skip(1).collect();
        let quick = args.iter().any(|a| a == "--quick");
        let mut c = if quick {
            Config {
                quick,
                size: 512,
                rounds: 1,
                frames: 5,
                warmup: 1,
                slow_frames: 2,
                slow_warmup: 0,
                slow_cap_s: 5.0,
                reference_frames: 1,
                sweep_sizes: vec![256, 512, 1024],
                sweep_counts: vec![1_000, 10_000, 100_000],
                sweep_frames: 5,
                sweep_warmup: 1,
                one_shot_runs: 3,
                bandwidth_mib: 64,
                only: None,
                sweeps: true,
            }
        } else {
            Config {
                quick,
                size: 1024,
                rounds: 3,
                frames: 7,
                warmup: 2,
                slow_frames: 3,
                slow_warmup: 1,
                slow_cap_s: 25.0,
                reference_frames: 3,
                sweep_sizes: vec![256, 512, 1024, 2048, 4096],
                sweep_counts: vec![1_000, 10_000, 100_000, 1_000_000],
                sweep_frames: 5,
                sweep_warmup: 1,
                // A one-shot process takes 5 to 80 ms, and single runs on
                // a busy machine move by half: 31 runs cost about 4 s.
                one_shot_runs: 31,
                bandwidth_mib: 256,
                only: None,
                sweeps: true,
            }
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "--quick" => {}
                "--no-sweeps" => c.sweeps = false,
                "--rounds" => {
                    c.rounds = it
                        .next()
                        .and_then(|v| v.parse().ok())
                        .filter(|&n: &usize| n > 0)
                        .ok_or("--rounds needs a positive number")?;
                }
                "--only" => {
                    let list = it.next().ok_or("--only needs scene names")?;
                    c.only = Some(list.split(',').map(str::to_owned).collect());
                }
                "-h" | "--help" => {
                    return Err(
                        "usage: softgl-bench [--quick] [--rounds N] [--only SCENE,...] \
                                [--no-sweeps]"
                            .into(),
                    )
                }
                other => return Err(format!("unknown option {other} (try --help)")),
            }
        }
        Ok(c)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Family {
    Softgl,
    Llvmpipe,
    Softpipe,
}

/// One implementation and setting: what it links, its environment, and
/// what its GL_RENDERER must say (so a Mesa-linked binary that somehow
/// loaded softgl, or the reverse, is caught).
#[derive(Clone, Debug)]
struct Imp {
    key: String,
    label: String,
    family: Family,
    /// The thread count asked for, where the implementation takes one.
    threads: Option<usize>,
    env: Vec<(String, String)>,
    slow: bool,
}

impl Imp {
    fn softgl(threads: usize) -> Imp {
        Imp {
            key: format!("softgl-{threads}t"),
            label: format!("softgl {threads}T"),
            family: Family::Softgl,
            threads: Some(threads),
            env: vec![("SOFTGL_THREADS".into(), threads.to_string())],
            slow: false,
        }
    }

    fn llvmpipe(threads: usize) -> Imp {
        Imp {
            key: format!("llvmpipe-{threads}t"),
            label: format!("llvmpipe {threads}T"),
            family: Family::Llvmpipe,
            threads: Some(threads),
            env: vec![
                ("GALLIUM_DRIVER".into(), "llvmpipe".into()),
                ("LP_NUM_THREADS".into(), threads.to_string()),
            ],
            slow: false,
        }
    }

    fn softpipe() -> Imp {
        Imp {
            key: "softpipe".into(),
            label: "softpipe".into(),
            family: Family::Softpipe,
            threads: None,
            env: vec![("GALLIUM_DRIVER".into(), "softpipe".into())],
            slow: true,
        }
    }

    /// softgl under `glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST)`,
    /// which the scene program calls when `BENCH_PERSPECTIVE_HINT=fastest`:
    /// the quality setting GL itself offers (softgl then textures in fixed
    /// point where it can).
    fn softgl_fastest(threads: usize) -> Imp {
        let mut imp = Imp::softgl(threads);
        imp.key.push_str("-fastest");
        imp.label.push_str(" FASTEST");
        imp.env.push(("BENCH_PERSPECTIVE_HINT".into(), "fastest".into()));
        imp
    }

    /// The reference: softgl's f64 reference mode (`SOFTGL_REFERENCE=1`:
    /// the generic path, exact per-fragment λ), single-threaded.
    fn reference() -> Imp {
        Imp {
            key: "reference".into(),
            label: "softgl reference (f64)".into(),
            family: Family::Softgl,
            threads: Some(1),
            env: vec![("SOFTGL_REFERENCE".into(), "1".into()), ("SOFTGL_THREADS".into(), "1".into())],
            slow: false,
        }
    }

    /// Default settings (no thread count asked for), for the one-shot runs.
    fn default_of(family: Family) -> Imp {
        let (key, env): (&str, Vec<(String, String)>) = match family {
            Family::Softgl => ("softgl", vec![]),
            Family::Llvmpipe => (
                "llvmpipe",
                vec![("GALLIUM_DRIVER".into(), "llvmpipe".into())],
            ),
            Family::Softpipe => (
                "softpipe",
                vec![("GALLIUM_DRIVER".into(), "softpipe".into())],
            ),
        };
        Imp {
            key: key.into(),
            label: key.into(),
            family,
            threads: None,
            env,
            slow: family == Family::Softpipe,
        }
    }

    fn expected_renderer(&self) -> &'static str {
        match self.family {
            Family::Softgl => "softgl",
            Family::Llvmpipe => "llvmpipe",
            Family::Softpipe => "softpipe",
        }
    }
}

/// A scene program, built for softgl and (maybe) Mesa.
struct Scene {
    stem: String,
    title: String,
    softgl: PathBuf,
    mesa: Option<PathBuf>,
}

impl Scene {
    fn exe(&self, imp: &Imp) -> Option<&Path> {
        match imp.family {
            Family::Softgl => Some(&self.softgl),
            Family::Llvmpipe | Family::Softpipe => self.mesa.as_deref(),
        }
    }
}

/// The title of a scene: the first line of its leading comment.
fn title_of(source: &Path) -> String {
    let text = fs::read_to_string(source).unwrap_or_default();
    let first = text.lines().next().unwrap_or("");
    let t = first
        .trim()
        .trim_start_matches("/*")
        .trim_end_matches("*/")
        .trim();
    if t.is_empty() {
        source
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    } else {
        t.to_owned()
    }
}

fn order_key(stem: &str) -> (usize, String) {
    (
        ORDER.iter().position(|s| *s == stem).unwrap_or(ORDER.len()),
        stem.to_owned(),
    )
}

/// One finished run of a scene program.
struct Sample {
    out: ProgramOutput,
    usage: cprog::Usage,
}

impl Sample {
    /// The process's own peak memory as it read it (VmHWM), else what
    /// `wait4` said (which on Linux starts at this process's own peak).
    fn peak_kib(&self) -> u64 {
        self.out.peak_rss_kib.unwrap_or(self.usage.max_rss_kib)
    }
}

struct Runner {
    /// What each implementation said it is: label → (GL_RENDERER, GL_VERSION).
    renderers: BTreeMap<String, (String, String)>,
    /// Runs whose program did not report its own peak memory.
    rss_fallbacks: usize,
}

impl Runner {
    #[allow(clippy::too_many_arguments)]
    fn run(
        &mut self,
        exe: &Path,
        imp: &Imp,
        (w, h): (u32, u32),
        frames: u32,
        warmup: u32,
        param: Option<u64>,
        image: Option<&Path>,
    ) -> cprog::Result<Sample> {
        let mut args: Vec<String> = vec![
            image.map_or("-".into(), |p| p.to_string_lossy().into_owned()),
            w.to_string(),
            h.to_string(),
            frames.to_string(),
            warmup.to_string(),
        ];
        if let Some(p) = param {
            args.push(p.to_string());
        }
        if let Some(p) = image {
            let _ = fs::remove_file(p);
        }
        let env: Vec<(&str, &str)> = imp
            .env
            .iter()
            .map(|(k, v)| (k.as_str(), v.as_str()))
            .collect();
        let (run, usage) = cprog::run_measured(exe, &args, &env)?;
        let out = bench::parse_output(&run.stdout);
        let renderer = out.renderer.clone().unwrap_or_default();
        if !renderer
            .to_ascii_lowercase()
            .contains(imp.expected_renderer())
        {
            return Err(cprog::Error(format!(
                "{} ran as {:?}, not {} (GL_RENDERER {renderer:?}): wrong library loaded",
                exe.display(),
                imp.label,
                imp.expected_renderer()
            )));
        }
        if frames > 0 && out.frame_ms.len() != frames as usize {
            return Err(cprog::Error(format!(
                "{} printed {} frame times, expected {frames}",
                exe.display(),
                out.frame_ms.len()
            )));
        }
        self.renderers
            .entry(imp.label.clone())
            .or_insert_with(|| (renderer, out.version.clone().unwrap_or_default()));
        if out.peak_rss_kib.is_none() {
            self.rss_fallbacks += 1;
        }
        Ok(Sample { out, usage })
    }
}

/// Everything measured for one scene and implementation at the main size.
#[derive(Default)]
struct Cell {
    frame_ms: Vec<f64>,
    max_rss_kib: u64,
    spent_s: f64,
    work: BTreeMap<String, f64>,
    image: Option<PathBuf>,
    error: Option<ImageErrors>,
    failure: Option<String>,
}

impl Cell {
    fn median_ms(&self) -> Option<f64> {
        bench::median(&self.frame_ms)
    }
}

type Cells = BTreeMap<(String, String), Cell>;

fn main() -> ExitCode {
    let config = match Config::from_args() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("softgl-bench: {e}");
            return ExitCode::from(2);
        }
    };
    match run_all(&config) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("softgl-bench: {e}");
            ExitCode::FAILURE
        }
    }
}

fn progress(msg: &str) {
    eprintln!("softgl-bench: {msg}");
}

fn run_all(config: &Config) -> cprog::Result<()> {
    let started = Instant::now();
    let libs = cprog::libraries(true)?;
    let mesa = cprog::mesa_available();
    let nproc = std::thread::available_parallelism().map_or(1, |n| n.get());

    let out_dir = cprog::repo_root().join("out").join("bench");
    let image_dir = out_dir.join("images");
    fs::create_dir_all(&image_dir)
        .map_err(|e| cprog::Error(format!("{}: {e}", image_dir.display())))?;
    let work = libs.join("c-programs").join("bench");
    let pam_dir = work.join("images");
    fs::create_dir_all(&pam_dir)
        .map_err(|e| cprog::Error(format!("{}: {e}", pam_dir.display())))?;

    // Build every scene for both libraries.
    let mut scenes = Vec::new();
    let mut notices = Vec::new();
    for source in cprog::bench_programs()? {
        let stem = source
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if config.only.as_ref().is_some_and(|o| !o.contains(&stem)) {
            continue;
        }
        let softgl = cprog::compile(&source, &Link::Softgl(libs.clone()), &work)?;
        let mesa_exe = if mesa {
            match cprog::compile(&source, &Link::Mesa, &work) {
                Ok(p) => Some(p),
                Err(e) => {
                    notices.push(format!("{stem} does not build against Mesa: {e}"));
                    None
                }
            }
        } else {
            None
        };
        scenes.push(Scene {
            title: title_of(&source),
            stem,
            softgl,
            mesa: mesa_exe,
        });
    }
    scenes.sort_by_key(|s| order_key(&s.stem));
    if scenes.is_empty() {
        return Err(cprog::Error("no scene to run".into()));
    }
    if !mesa {
        notices.push(
            "Mesa's libOSMesa was not found (`pkg-config --exists osmesa` failed; \
             apt-get install libosmesa6-dev): softgl columns only."
                .into(),
        );
    }

    let mut threads = vec![1];
    if nproc > 1 {
        threads.push(nproc);
    }
    let mut imps: Vec<Imp> = threads.iter().map(|&t| Imp::softgl(t)).collect();
    if mesa {
        imps.extend(threads.iter().map(|&t| Imp::llvmpipe(t)));
        imps.push(Imp::softpipe());
    }
    // The quality setting, timed in the same rounds but reported apart.
    let fastest: Vec<Imp> = threads.iter().map(|&t| Imp::softgl_fastest(t)).collect();
    let reference = Imp::reference();
    let mut runner = Runner {
        renderers: BTreeMap::new(),
        rss_fallbacks: 0,
    };

    progress("measuring memory bandwidth");
    let bandwidth = measure_bandwidth(config.bandwidth_mib);

    // The cores' speed before, between and after the main table's rounds.
    let mut probes: Vec<(String, Vec<steadiness::CoreProbe>)> = vec![("before round 1".into(), steadiness::probe(nproc))];

    // The main table: rounds of A B C … per scene.
    let size = (config.size, config.size);
    let mut cells: Cells = BTreeMap::new();
    for round in 0..config.rounds {
        for scene in &scenes {
            for imp in imps.iter().chain(&fastest) {
                let Some(exe) = scene.exe(imp) else { continue };
                let cell = cells
                    .entry((scene.stem.clone(), imp.key.clone()))
                    .or_default();
                if cell.failure.is_some() || (imp.slow && cell.spent_s > config.slow_cap_s) {
                    continue;
                }
                let (frames, warmup) = if imp.slow {
                    (config.slow_frames, config.slow_warmup)
                } else {
                    (config.frames, config.warmup)
                };
                let image =
                    (round == 0).then(|| pam_dir.join(format!("{}-{}.pam", scene.stem, imp.key)));
                let t0 = Instant::now();
                match runner.run(exe, imp, size, frames, warmup, None, image.as_deref()) {
                    Ok(s) => {
                        cell.spent_s += t0.elapsed().as_secs_f64();
                        cell.frame_ms.extend(&s.out.frame_ms);
                        cell.max_rss_kib = cell.max_rss_kib.max(s.peak_kib());
                        cell.work = s.out.work;
                        if image.is_some() {
                            cell.image = image;
                        }
                        progress(&format!(
                            "round {}/{} {} {}: {} ms/frame",
                            round + 1,
                            config.rounds,
                            scene.stem,
                            imp.label,
                            sig3(bench::median(&s.out.frame_ms).unwrap_or(f64::NAN))
                        ));
                    }
                    Err(e) => {
                        progress(&format!("{} {} failed: {e}", scene.stem, imp.label));
                        cell.failure = Some(first_line(&e.0));
                    }
                }
            }
        }
        probes.push((format!("after round {}", round + 1), steadiness::probe(nproc)));
    }

    // The reference images, and every implementation's error against them.
    let mut ref_cells: BTreeMap<String, Cell> = BTreeMap::new();
    for scene in &scenes {
        let image = pam_dir.join(format!("{}-reference.pam", scene.stem));
        let mut cell = Cell::default();
        match runner.run(
            &scene.softgl,
            &reference,
            size,
            config.reference_frames,
            0,
            None,
            Some(&image),
        ) {
            Ok(s) => {
                progress(&format!("{} reference image", scene.stem));
                cell.max_rss_kib = s.peak_kib();
                cell.frame_ms = s.out.frame_ms;
                cell.image = Some(image);
            }
            Err(e) => cell.failure = Some(first_line(&e.0)),
        }
        ref_cells.insert(scene.stem.clone(), cell);
    }
    for scene in &scenes {
        let reference_image = ref_cells[&scene.stem]
            .image
            .as_deref()
            .and_then(|p| images::read_netpbm(p).ok());
        if let Some(r) = &reference_image {
            let _ = images::save_png(r, &image_dir.join(format!("{}-reference.png", scene.stem)));
        }
        for imp in imps.iter().chain(&fastest) {
            let Some(cell) = cells.get_mut(&(scene.stem.clone(), imp.key.clone())) else {
                continue;
            };
            let Some(actual) = cell
                .image
                .as_deref()
                .and_then(|p| images::read_netpbm(p).ok())
            else {
                continue;
            };
            let _ = images::save_png(
                &actual,
                &image_dir.join(format!("{}-{}.png", scene.stem, imp.key)),
            );
            if let Some(r) = &reference_image {
                cell.error = bench::image_error(r, &actual);
                if cell.error.is_some_and(|e| e.max_any() > 1) {
                    let _ = images::save_png(
                        &images::diff_image(r, &actual, 1),
                        &image_dir.join(format!("{}-{}-diff.png", scene.stem, imp.key)),
                    );
                }
            }
        }
    }
    // softgl's images at each thread count, byte for byte, per setting.
    let identical = |set: &[Imp]| -> BTreeMap<String, Option<bool>> {
        let mut same_bytes = BTreeMap::new();
        for scene in &scenes {
            let imgs: Vec<Option<RgbaImage>> = set
                .iter()
                .filter(|i| i.family == Family::Softgl)
                .map(|i| {
                    cells
                        .get(&(scene.stem.clone(), i.key.clone()))
                        .and_then(|c| c.image.as_deref())
                        .and_then(|p| images::read_netpbm(p).ok())
                })
                .collect();
            let same = if imgs.iter().all(Option::is_some) && imgs.len() > 1 {
                Some(imgs.windows(2).all(|w| w[0] == w[1]))
            } else {
                None
            };
            same_bytes.insert(scene.stem.clone(), same);
        }
        same_bytes
    };
    let identical_across_threads = identical(&imps);
    let fastest_identical = identical(&fastest);

    // Growth: resolution and triangle count.
    let sweep_imps: Vec<Imp> = imps.iter().filter(|i| !i.slow).cloned().collect();
    let mut res_sweep: BTreeMap<(String, String, u32), f64> = BTreeMap::new();
    let mut count_sweep: BTreeMap<(String, u64), f64> = BTreeMap::new();
    if config.sweeps {
        for &s in &config.sweep_sizes {
            for scene in scenes
                .iter()
                .filter(|s| RESOLUTION_SCENES.contains(&s.stem.as_str()))
            {
                for imp in &sweep_imps {
                    let Some(exe) = scene.exe(imp) else { continue };
                    match runner.run(
                        exe,
                        imp,
                        (s, s),
                        config.sweep_frames,
                        config.sweep_warmup,
                        None,
                        None,
                    ) {
                        Ok(r) => {
                            let ms = bench::median(&r.out.frame_ms).unwrap_or(f64::NAN);
                            progress(&format!(
                                "{} at {s}² {}: {} ms",
                                scene.stem,
                                imp.label,
                                sig3(ms)
                            ));
                            res_sweep.insert((scene.stem.clone(), imp.key.clone(), s), ms);
                        }
                        Err(e) => {
                            progress(&format!("{} at {s}² {} failed: {e}", scene.stem, imp.label))
                        }
                    }
                }
            }
        }
        if let Some(scene) = scenes.iter().find(|s| s.stem == COUNT_SCENE) {
            for &n in &config.sweep_counts {
                for imp in &sweep_imps {
                    let Some(exe) = scene.exe(imp) else { continue };
                    match runner.run(
                        exe,
                        imp,
                        size,
                        config.sweep_frames,
                        config.sweep_warmup,
                        Some(n),
                        None,
                    ) {
                        Ok(r) => {
                            let ms = bench::median(&r.out.frame_ms).unwrap_or(f64::NAN);
                            progress(&format!(
                                "{} × {n} {}: {} ms",
                                scene.stem,
                                imp.label,
                                sig3(ms)
                            ));
                            count_sweep.insert((imp.key.clone(), n), ms);
                        }
                        Err(e) => progress(&format!("{n} triangles {} failed: {e}", imp.label)),
                    }
                }
            }
        }
    }

    // The one-shot process, at each implementation's default settings.
    let mut one_shot: Vec<(Imp, Vec<OneShot>, Option<String>)> = Vec::new();
    if let Some(scene) = scenes.iter().find(|s| s.stem == ONE_SHOT_SCENE) {
        let families: Vec<Family> = if mesa {
            vec![Family::Softgl, Family::Llvmpipe, Family::Softpipe]
        } else {
            vec![Family::Softgl]
        };
        one_shot = families
            .iter()
            .map(|&f| (Imp::default_of(f), Vec::new(), None))
            .collect();
        for _ in 0..config.one_shot_runs {
            for (imp, usages, failure) in one_shot.iter_mut() {
                let Some(exe) = scene.exe(imp) else { continue };
                if failure.is_some() {
                    continue;
                }
                match runner.run(exe, imp, ONE_SHOT_SIZE, 1, 0, None, None) {
                    Ok(s) => usages.push(OneShot {
                        wall_ms: s.usage.wall.as_secs_f64() * 1e3,
                        peak_mib: s.peak_kib() as f64 / 1024.0,
                    }),
                    Err(e) => *failure = Some(first_line(&e.0)),
                }
            }
        }
        progress("one-shot processes measured");
    }
    probes.push(("at the end".into(), steadiness::probe(nproc)));

    let ctx = Report {
        config,
        nproc,
        mesa,
        reference: &reference,
        scenes: &scenes,
        imps: &imps,
        fastest: &fastest,
        fastest_identical: &fastest_identical,
        cells: &cells,
        ref_cells: &ref_cells,
        identical_across_threads: &identical_across_threads,
        sweep_imps: &sweep_imps,
        res_sweep: &res_sweep,
        count_sweep: &count_sweep,
        one_shot: &one_shot,
        bandwidth,
        probes: &probes,
        renderers: &runner.renderers,
        rss_fallbacks: runner.rss_fallbacks,
        notices: &notices,
        elapsed_s: started.elapsed().as_secs_f64(),
    };
    let plot_path = out_dir.join("runtime_vs_error.png");
    let plot_note = match plot(&ctx, &plot_path) {
        Ok(note) => note,
        Err(e) => Some(format!("the plot could not be drawn: {e}")),
    };
    let md = ctx.markdown(plot_note.as_deref());
    let report_path = out_dir.join("report.md");
    fs::write(&report_path, &md)
        .map_err(|e| cprog::Error(format!("{}: {e}", report_path.display())))?;
    print!("{md}");
    progress(&format!(
        "wrote {} and {} in {:.0} s",
        report_path.display(),
        plot_path.display(),
        started.elapsed().as_secs_f64()
    ));
    Ok(())
}

fn first_line(s: &str) -> String {
    s.lines().next().unwrap_or("").to_owned()
}

/// Single-threaded memset and memcpy rates over a buffer of `mib` MiB, best
/// of five, in GB/s (10⁹ bytes). memcpy counts the bytes copied once.
struct Bandwidth {
    mib: usize,
    memset_gbs: f64,
    memcpy_gbs: f64,
}

fn measure_bandwidth(mib: usize) -> Bandwidth {
    let n = mib << 20;
    let mut a = vec![0u8; n];
    let mut b = vec![0u8; n];
    // Touch every page first, so the timed passes measure memory, not faults.
    a.fill(1);
    b.fill(2);
    let mut best_set = f64::INFINITY;
    let mut best_copy = f64::INFINITY;
    for i in 0..5u8 {
        let t = Instant::now();
        a.fill(i.wrapping_add(3));
        std::hint::black_box(&mut a);
        best_set = best_set.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        b.copy_from_slice(&a);
        std::hint::black_box(&mut b);
        best_copy = best_copy.min(t.elapsed().as_secs_f64());
    }
    Bandwidth {
        mib,
        memset_gbs: n as f64 / best_set / 1e9,
        memcpy_gbs: n as f64 / best_copy / 1e9,
    }
}

struct Report<'a> {
    config: &'a Config,
    nproc: usize,
    mesa: bool,
    reference: &'a Imp,
    scenes: &'a [Scene],
    imps: &'a [Imp],
    /// softgl under `GL_FASTEST`, at the same thread counts.
    fastest: &'a [Imp],
    fastest_identical: &'a BTreeMap<String, Option<bool>>,
    cells: &'a Cells,
    ref_cells: &'a BTreeMap<String, Cell>,
    identical_across_threads: &'a BTreeMap<String, Option<bool>>,
    sweep_imps: &'a [Imp],
    res_sweep: &'a BTreeMap<(String, String, u32), f64>,
    count_sweep: &'a BTreeMap<(String, u64), f64>,
    one_shot: &'a [(Imp, Vec<OneShot>, Option<String>)],
    rss_fallbacks: usize,
    bandwidth: Bandwidth,
    /// The cores' probe times ([`steadiness::probe`]) at each point of the run.
    probes: &'a [(String, Vec<steadiness::CoreProbe>)],
    renderers: &'a BTreeMap<String, (String, String)>,
    notices: &'a [String],
    elapsed_s: f64,
}

/// "yes" where softgl's images at every thread count were identical,
/// "**no**" where they were not, "–" where some image is missing.
fn same_bytes(identical: Option<&Option<bool>>) -> String {
    match identical {
        Some(Some(true)) => "yes".into(),
        Some(Some(false)) => "**no**".into(),
        _ => "–".into(),
    }
}

fn mib(kib: u64) -> String {
    format!("{:.1}", kib as f64 / 1024.0)
}

fn ratio(x: f64) -> String {
    if x.is_finite() {
        format!("{}×", sig3(x))
    } else {
        "–".into()
    }
}

fn cpu_model() -> String {
    fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

impl Report<'_> {
    fn cell(&self, scene: &str, imp: &Imp) -> Option<&Cell> {
        self.cells.get(&(scene.to_owned(), imp.key.clone()))
    }

    fn ms(&self, scene: &str, imp: &Imp) -> Option<f64> {
        self.cell(scene, imp).and_then(Cell::median_ms)
    }

    fn imp_of(&self, family: Family, threads: Option<usize>) -> Option<&Imp> {
        self.imps
            .iter()
            .find(|i| i.family == family && (threads.is_none() || i.threads == threads))
    }

    /// "3/0 · 120 · 51.4" for a cell: max |Δ| RGB / A, pixels off by more
    /// than 1, PSNR.
    fn error_cell(&self, scene: &str, imp: &Imp) -> String {
        match self.cell(scene, imp) {
            Some(Cell { error: Some(e), .. }) => format!(
                "{}/{} · {} · {}",
                e.max_rgb,
                e.max_alpha,
                e.pixels_over_1,
                if e.psnr_db.is_finite() {
                    format!("{:.1}", e.psnr_db)
                } else {
                    "∞".into()
                }
            ),
            Some(Cell {
                failure: Some(_), ..
            }) => "failed".into(),
            _ => "–".into(),
        }
    }

    /// The `GL_FASTEST` section: softgl under the hint against softgl's
    /// default, against llvmpipe at the same thread count, and its error.
    fn fastest_section(&self, md: &mut String) {
        if self.fastest.is_empty() {
            return;
        }
        md.push_str("## GL_FASTEST: softgl's faster, less exact setting

");
        md.push_str(
            "The same scene programs with `glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST)` \
             (`BENCH_PERSPECTIVE_HINT=fastest`), timed in the same rounds as the tables above. \
             Under it softgl textures from 8-bit texels with fixed-point taps and `f32` \
             filters and combiners where every unit of a draw has a 2D texture of 8-bit \
             components and REPLACE, MODULATE or DOT3 (the levels and λ are the default's, \
             each filtered texel within 0.01 steps of the exact one, nothing rounded between \
             units); every other draw is unchanged, so the other scenes should match the \
             default. Mesa's drivers are not rerun: their times and errors above are those of \
             the default hint. \"same bytes\": softgl's images under the hint at each thread \
             count are identical.\n\n",
        );
        let mut header: Vec<String> = vec!["scene".into()];
        header.extend(self.fastest.iter().map(|i| i.label.clone()));
        let defaults: Vec<Option<&Imp>> =
            self.fastest.iter().map(|f| self.imp_of(Family::Softgl, f.threads)).collect();
        let mesas: Vec<Option<&Imp>> =
            self.fastest.iter().map(|f| self.imp_of(Family::Llvmpipe, f.threads)).collect();
        for f in self.fastest {
            header.push(format!("vs softgl {}T default", f.threads.unwrap_or(1)));
        }
        for (f, m) in self.fastest.iter().zip(&mesas) {
            if m.is_some() {
                header.push(format!("vs llvmpipe {}T", f.threads.unwrap_or(1)));
            }
        }
        header.push(format!("error, {}", self.fastest[0].label));
        if let Some(m) = mesas.iter().flatten().next() {
            header.push(format!("error, {}", m.label));
        }
        header.push("same bytes".into());
        let mut t = Table::new(header);
        let speed = |scene: &str, ours: &Imp, theirs: Option<&Imp>| -> String {
            match (self.ms(scene, ours), theirs.and_then(|i| self.ms(scene, i))) {
                (Some(o), Some(t)) => ratio(t / o),
                _ => "–".into(),
            }
        };
        for s in self.scenes {
            let mut row = vec![s.title.clone()];
            row.extend(self.fastest.iter().map(|i| self.time_cell(&s.stem, i)));
            for (f, d) in self.fastest.iter().zip(&defaults) {
                row.push(speed(&s.stem, f, *d));
            }
            for (f, m) in self.fastest.iter().zip(&mesas) {
                if m.is_some() {
                    row.push(speed(&s.stem, f, *m));
                }
            }
            row.push(self.error_cell(&s.stem, &self.fastest[0]));
            if let Some(m) = mesas.iter().flatten().next() {
                row.push(self.error_cell(&s.stem, m));
            }
            row.push(same_bytes(self.fastest_identical.get(&s.stem)));
            t.row(row);
        }
        md.push_str(&t.render());
        md.push('\n');
    }

    /// "12.6 ms · 83.2 Mpx/s" for a cell.
    fn time_cell(&self, scene: &str, imp: &Imp) -> String {
        let Some(c) = self.cell(scene, imp) else {
            return "–".into();
        };
        if let Some(f) = &c.failure {
            return format!("failed: {f}");
        }
        let Some(ms) = c.median_ms() else {
            return "–".into();
        };
        let mut s = format!("{} ms", sig3(ms));
        if let Some(rate) = throughput(&c.work, ms) {
            write!(s, " · {rate}").unwrap();
        }
        if imp.slow {
            write!(s, " (n={})", c.frame_ms.len()).unwrap();
        }
        s
    }

    /// The cores' probe times through the run, and their spread.
    fn steadiness_section(&self, md: &mut String) {
        md.push_str("## Machine steadiness\n\n");
        let Some((alu, mem)) = steadiness::spread(self.probes) else {
            md.push_str("No core could be probed.\n\n");
            return;
        };
        let cores: BTreeSet<usize> = self.probes.iter().flat_map(|(_, p)| p.iter().map(|c| c.core)).collect();
        writeln!(
            md,
            "Every core at once, one thread pinned to each, before the first round, after each \
             round of the tables above and at the end of the run: the same integer work ({} \
             dependent shift-xor-multiplies, no memory), in ms, then one `memset` pass over {} \
             MiB of its own memory, in GB/s. On a machine that keeps its speed each column \
             keeps its value; here the slowest integer work took **{:.2}×** the fastest, and \
             the fastest memory pass ran **{:.2}×** the slowest. Where a core or the memory \
             slowed, the runs then in progress ran slower, and the ratios of that round are \
             less sure (each ratio compares implementations run in turn within minutes).\n",
            steadiness::PROBE_STEPS,
            steadiness::probe_bytes(cores.len()) >> 20,
            alu,
            mem
        )
        .unwrap();
        let mut header: Vec<String> = vec!["when".into()];
        header.extend(cores.iter().map(|c| format!("core {c}: ms · GB/s")));
        let mut t = Table::new(header);
        for (when, p) in self.probes {
            let mut row = vec![when.clone()];
            row.extend(cores.iter().map(|&c| {
                p.iter().find(|x| x.core == c).map_or("–".into(), |x| format!("{:.1} · {:.1}", x.alu_ms, x.memset_gbs))
            }));
            t.row(row);
        }
        md.push_str(&t.render());
        md.push('\n');
    }

    fn markdown(&self, plot_note: Option<&str>) -> String {
        let mut md = String::new();
        let c = self.config;
        md.push_str("# softgl-bench\n\n");
        writeln!(
            md,
            "Machine: {}, {} cores. Run{}: {}×{} pixels, {} scenes, {} round(s) alternating the \
             implementations (A B C … per scene, then the next scene, then the next round); \
             each run is its own process that renders {} warm-up frames and times {} frames \
             one by one around [draw + glFinish] (softpipe: {} warm-up, {} timed, its later \
             rounds skipped once it has spent {:.0} s on a scene). ms/frame is the median of \
             all timed frames of all rounds. Total time of this run: {:.0} s.\n",
            cpu_model(),
            self.nproc,
            if c.quick { " (--quick)" } else { "" },
            c.size,
            c.size,
            self.scenes.len(),
            c.rounds,
            c.warmup,
            c.frames,
            c.slow_warmup,
            c.slow_frames,
            c.slow_cap_s,
            self.elapsed_s
        )
        .unwrap();
        writeln!(
            md,
            "Reference image: softgl with `SOFTGL_REFERENCE=1` (the spec's equations in f64, \
             generic path, exact per-fragment texture λ, 1 thread), same C scene, same size. \
             It shares softgl's coverage rule: softgl's errors are arithmetic only, while \
             Mesa's include edge placement (pixels its rasterizer covers differently).\n"
        )
        .unwrap();
        if let Some((alu, mem)) = steadiness::spread(self.probes) {
            writeln!(
                md,
                "The machine's speed during the run (see Machine steadiness): the slowest core \
                 probe took {alu:.2}× the fastest, and the fastest memory pass ran {mem:.2}× the \
                 slowest.\n"
            )
            .unwrap();
        }
        md.push_str("Implementations (GL_RENDERER, GL_VERSION as each program printed them):\n\n");
        for (label, (r, v)) in self.renderers {
            writeln!(md, "- {label}: `{r}`, `{v}`").unwrap();
        }
        md.push('\n');
        for n in self.notices {
            writeln!(md, "> Notice: {n}\n").unwrap();
        }

        // Run time and ratios.
        md.push_str("## Run time\n\n");
        md.push_str(
            "Cells: median ms/frame · throughput (Mpx/s: fragments the scene draws per \
             second, clears not counted, though the frame's time includes them; Mtri/s: \
             triangles submitted per second). Speed ratios are the other implementation's \
             time over softgl's at the same thread count (softpipe, single-threaded, \
             against softgl 1T): above 1× softgl is faster.\n\n",
        );
        let sg1 = self.imp_of(Family::Softgl, Some(1));
        let sgn = self
            .imp_of(Family::Softgl, Some(self.nproc))
            .filter(|_| self.nproc > 1);
        let lp1 = self.imp_of(Family::Llvmpipe, Some(1));
        let lpn = self
            .imp_of(Family::Llvmpipe, Some(self.nproc))
            .filter(|_| self.nproc > 1);
        let sp = self.imp_of(Family::Softpipe, None);
        let mut header: Vec<String> = vec!["scene".into()];
        header.extend(self.imps.iter().map(|i| i.label.clone()));
        let mut ratio_cols: Vec<(String, &Imp, &Imp)> = Vec::new();
        if let (Some(a), Some(b)) = (sg1, lp1) {
            ratio_cols.push(("vs llvmpipe 1T".into(), a, b));
        }
        if let (Some(a), Some(b)) = (sgn, lpn) {
            ratio_cols.push((format!("vs llvmpipe {}T", self.nproc), a, b));
        }
        if let (Some(a), Some(b)) = (sg1, sp) {
            ratio_cols.push(("vs softpipe".into(), a, b));
        }
        header.extend(ratio_cols.iter().map(|r| r.0.clone()));
        let mut t = Table::new(header);
        for s in self.scenes {
            let mut row = vec![s.title.clone()];
            row.extend(self.imps.iter().map(|i| self.time_cell(&s.stem, i)));
            for (_, ours, theirs) in &ratio_cols {
                let r = match (self.ms(&s.stem, ours), self.ms(&s.stem, theirs)) {
                    (Some(o), Some(t)) => t / o,
                    _ => f64::NAN,
                };
                row.push(ratio(r));
            }
            t.row(row);
        }
        for (stem, title, needs) in self.planned() {
            let mut row = vec![
                title.to_owned(),
                format!("not yet available (needs {needs})"),
            ];
            row.resize(self.imps.len() + 1 + ratio_cols.len(), String::new());
            let _ = stem;
            t.row(row);
        }
        md.push_str(&t.render());
        md.push('\n');

        // Error.
        md.push_str("## Error against the reference image\n\n");
        md.push_str(
            "Cells: max |Δ| in 8-bit steps, RGB / A · pixels with some channel (RGB or A) off \
             by more than 1 · PSNR over R, G, B and A in dB (∞: identical). The last frame of \
             the first round is compared; every image is in `out/bench/images/` (with a \
             `-diff.png` where some channel is off by more than 1: magenta marks the pixels). \
             Edge placement counts here too: where two rasterizers disagree on coverage, a \
             whole pixel differs.\n\n",
        );
        let mut header: Vec<String> = vec!["scene".into(), "pixels".into()];
        header.extend(self.imps.iter().map(|i| i.label.clone()));
        let mut t = Table::new(header);
        for s in self.scenes {
            let mut row = vec![s.title.clone(), format!("{}²", c.size)];
            for i in self.imps {
                row.push(self.error_cell(&s.stem, i));
            }
            t.row(row);
        }
        md.push_str(&t.render());
        md.push('\n');

        self.fastest_section(&mut md);

        // Memory.
        md.push_str("## Peak memory\n\n");
        md.push_str(
            "MiB: the peak resident memory of the scene's process, the largest over its runs, \
             as the program reads it from `VmHWM` in /proc/self/status just before it exits. \
             (Not `ru_maxrss` from `wait4`: on Linux a child's `ru_maxrss` starts at its \
             parent's peak, because `exec` folds in the high-water mark of the memory it \
             replaces, and this benchmark's own process is the larger one.) It is everything \
             resident in that process at its peak: the program's malloc'd colour buffer \
             (4 bytes a pixel) and read-back copy (as much again), the scene's vertex data, the \
             library's own depth buffer and working memory, thread stacks, JIT code, and the \
             pages of shared libraries it touched (libLLVM for llvmpipe). So it is what the \
             process costs the machine, not the renderer's heap alone.\n\n",
        );
        if self.rss_fallbacks > 0 {
            writeln!(
                md,
                "({} run(s) could not read VmHWM; for those the number is `ru_maxrss`, an \
                 upper bound.)\n",
                self.rss_fallbacks
            )
            .unwrap();
        }
        let mut header: Vec<String> = vec!["scene".into()];
        header.extend(self.imps.iter().map(|i| i.label.clone()));
        header.push(self.reference.label.clone());
        let mut t = Table::new(header);
        for s in self.scenes {
            let mut row = vec![s.title.clone()];
            for i in self.imps {
                row.push(
                    self.cell(&s.stem, i)
                        .filter(|c| c.max_rss_kib > 0)
                        .map_or("–".into(), |c| mib(c.max_rss_kib)),
                );
            }
            row.push(
                self.ref_cells
                    .get(&s.stem)
                    .filter(|c| c.max_rss_kib > 0)
                    .map_or("–".into(), |c| mib(c.max_rss_kib)),
            );
            t.row(row);
        }
        md.push_str(&t.render());
        md.push('\n');

        // Reference timing, as a quality setting of its own.
        md.push_str("## The reference path's own time\n\n");
        let mut t = Table::new(["scene", "ms/frame", "slower than softgl 1T by"]);
        for s in self.scenes {
            let r = self.ref_cells.get(&s.stem);
            let ms = r.and_then(Cell::median_ms);
            let vs = match (ms, sg1.and_then(|i| self.ms(&s.stem, i))) {
                (Some(r), Some(f)) => ratio(r / f),
                _ => "–".into(),
            };
            t.row([
                s.title.clone(),
                ms.map_or("–".into(), |m| {
                    format!("{} (n={})", sig3(m), r.map_or(0, |c| c.frame_ms.len()))
                }),
                vs,
            ]);
        }
        writeln!(
            md,
            "{} at {}², {} timed frame(s), no warm-up (the run that made the reference image).\n",
            self.reference.label, c.size, c.reference_frames
        )
        .unwrap();
        md.push_str(&t.render());
        md.push('\n');

        // Threads.
        md.push_str("## Cost against thread count\n\n");
        let thread_list: Vec<usize> = self
            .imps
            .iter()
            .filter(|i| i.family == Family::Softgl)
            .filter_map(|i| i.threads)
            .collect();
        writeln!(
            md,
            "ms/frame from the run-time table; speed-up = 1T time / {}T time. softgl reads \
             `SOFTGL_THREADS` (it splits a batch into row bands, and keeps batches covering \
             fewer than `SOFTGL_THREAD_MIN_PIXELS` pixels on one thread); llvmpipe reads \
             `LP_NUM_THREADS`. The last column compares \
             softgl's images at every thread count byte for byte.\n",
            self.nproc
        )
        .unwrap();
        let mut header: Vec<String> = vec!["scene".into()];
        for fam in [Family::Softgl, Family::Llvmpipe] {
            if fam == Family::Llvmpipe && !self.mesa {
                continue;
            }
            let name = if fam == Family::Softgl {
                "softgl"
            } else {
                "llvmpipe"
            };
            for &t in &thread_list {
                header.push(format!("{name} {t}T"));
            }
            header.push(format!("{name} speed-up"));
        }
        header.push("softgl images identical".into());
        let mut t = Table::new(header);
        for s in self.scenes {
            let mut row = vec![s.title.clone()];
            for fam in [Family::Softgl, Family::Llvmpipe] {
                if fam == Family::Llvmpipe && !self.mesa {
                    continue;
                }
                let times: Vec<Option<f64>> = thread_list
                    .iter()
                    .map(|&n| self.imp_of(fam, Some(n)).and_then(|i| self.ms(&s.stem, i)))
                    .collect();
                for tm in &times {
                    row.push(tm.map_or("–".into(), sig3));
                }
                row.push(
                    match (
                        times.first().copied().flatten(),
                        times.last().copied().flatten(),
                    ) {
                        (Some(a), Some(b)) if times.len() > 1 => ratio(a / b),
                        _ => "–".into(),
                    },
                );
            }
            row.push(same_bytes(self.identical_across_threads.get(&s.stem)));
            t.row(row);
        }
        md.push_str(&t.render());
        md.push('\n');

        self.steadiness_section(&mut md);

        // Bandwidth.
        let bw = &self.bandwidth;
        md.push_str("## Memory bandwidth\n\n");
        writeln!(
            md,
            "Measured in this run, one thread, best of 5 passes over {} MiB: memset **{:.1} GB/s** \
             (bytes written per second); memcpy {:.1} GB/s (bytes copied per second; the memory \
             moves twice that, a read and a write). A fill scene's rate is the least number of \
             bytes its frame must write to the colour and depth buffers (as the scene states \
             it: 4 per colour write, 4 per depth write, clears included) over its time, and \
             its fraction is that rate over memset's. llvmpipe's threaded rate can exceed a \
             one-thread memset.\n",
            bw.mib, bw.memset_gbs, bw.memcpy_gbs
        )
        .unwrap();
        let bw_imps: Vec<&Imp> = self.imps.iter().filter(|i| !i.slow).collect();
        let mut header: Vec<String> = vec!["scene".into(), "MiB written/frame".into()];
        header.extend(
            bw_imps
                .iter()
                .map(|i| format!("{} GB/s (of memset)", i.label)),
        );
        let mut t = Table::new(header);
        for s in self.scenes {
            let Some(bytes) = self.imps.iter().find_map(|i| {
                self.cell(&s.stem, i)
                    .and_then(|c| c.work.get("bytes_written").copied())
            }) else {
                continue;
            };
            let mut row = vec![s.title.clone(), format!("{:.1}", bytes / (1024.0 * 1024.0))];
            for i in &bw_imps {
                row.push(match self.ms(&s.stem, i) {
                    Some(ms) => {
                        let gbs = bytes / (ms * 1e-3) / 1e9;
                        format!("{:.2} ({:.0}%)", gbs, 100.0 * gbs / bw.memset_gbs)
                    }
                    None => "–".into(),
                });
            }
            t.row(row);
        }
        md.push_str(&t.render());
        md.push('\n');

        // Growth.
        if c.sweeps {
            md.push_str("## Cost against resolution\n\n");
            writeln!(
                md,
                "ms/frame (median of {} timed frames after {} warm-up, one run each) of the same \
                 picture at each size. The exponent k fits time ∝ pixelsᵏ by least squares on \
                 log-log axes, over all sizes and over 1024² and up (1 = linear in pixels; \
                 fixed per-frame costs pull it below 1 at small sizes). The triangle scene \
                 keeps its triangles in a fixed 1024-unit world, so they grow with the \
                 resolution.\n",
                c.sweep_frames, c.sweep_warmup
            )
            .unwrap();
            let mut header: Vec<String> = vec!["size".into()];
            let mut cols: Vec<(String, &Imp)> = Vec::new();
            for stem in RESOLUTION_SCENES {
                for imp in self.sweep_imps {
                    cols.push((stem.to_string(), imp));
                    header.push(format!("{stem} {}", imp.label));
                }
            }
            let mut t = Table::new(header);
            for &s in &c.sweep_sizes {
                let mut row = vec![format!("{s}²")];
                for (stem, imp) in &cols {
                    row.push(
                        self.res_sweep
                            .get(&(stem.clone(), imp.key.clone(), s))
                            .map_or("–".into(), |&ms| sig3(ms)),
                    );
                }
                t.row(row);
            }
            for (label, min) in [("exponent k (all)", 0u32), ("exponent k (≥ 1024²)", 1024)] {
                let mut row = vec![label.to_owned()];
                for (stem, imp) in &cols {
                    let pts: Vec<(f64, f64)> = c
                        .sweep_sizes
                        .iter()
                        .filter(|&&s| s >= min)
                        .filter_map(|&s| {
                            self.res_sweep
                                .get(&(stem.clone(), imp.key.clone(), s))
                                .map(|&ms| (f64::from(s) * f64::from(s), ms))
                        })
                        .collect();
                    row.push(bench::loglog_slope(&pts).map_or("–".into(), |k| format!("{k:.2}")));
                }
                t.row(row);
            }
            md.push_str(&t.render());
            md.push('\n');

            md.push_str("## Cost against triangle count\n\n");
            writeln!(
                md,
                "`{COUNT_SCENE}` at {}² with N triangles of 10–50 pixels each: ms/frame · \
                 Mtri/s. k fits time ∝ Nᵏ.\n",
                c.size
            )
            .unwrap();
            let mut header: Vec<String> = vec!["triangles".into()];
            header.extend(self.sweep_imps.iter().map(|i| i.label.clone()));
            let mut t = Table::new(header);
            for &n in &c.sweep_counts {
                let mut row = vec![format!("{n}")];
                for imp in self.sweep_imps {
                    row.push(
                        self.count_sweep
                            .get(&(imp.key.clone(), n))
                            .map_or("–".into(), |&ms| {
                                format!("{} ms · {} Mtri/s", sig3(ms), sig3(n as f64 / ms / 1e3))
                            }),
                    );
                }
                t.row(row);
            }
            let mut row = vec!["exponent k".to_owned()];
            for imp in self.sweep_imps {
                let pts: Vec<(f64, f64)> = c
                    .sweep_counts
                    .iter()
                    .filter_map(|&n| {
                        self.count_sweep
                            .get(&(imp.key.clone(), n))
                            .map(|&ms| (n as f64, ms))
                    })
                    .collect();
                row.push(bench::loglog_slope(&pts).map_or("–".into(), |k| format!("{k:.2}")));
            }
            t.row(row);
            md.push_str(&t.render());
            md.push('\n');
        }

        // One-shot.
        if !self.one_shot.is_empty() {
            md.push_str("## One-shot process\n\n");
            writeln!(
                md,
                "What a CI job that renders one picture per process pays: `{ONE_SHOT_SCENE}` at \
                 {}×{} (each panel the lecture's 256² picture) as a whole process — start, load \
                 the library, create the context, draw the three examples once, glFinish, read \
                 back with glReadPixels, exit — at each implementation's default settings (no \
                 thread variable set). Wall time from spawn to reap and peak RSS, median of {} \
                 runs (min–max), alternating.\n",
                ONE_SHOT_SIZE.0, ONE_SHOT_SIZE.1, c.one_shot_runs
            )
            .unwrap();
            let sg = self
                .one_shot
                .iter()
                .find(|(i, _, _)| i.family == Family::Softgl);
            let sg_wall = sg.and_then(|(_, u, _)| bench::median(&walls(u)));
            let sg_rss = sg.and_then(|(_, u, _)| bench::median(&rss(u)));
            let mut t = Table::new([
                "implementation",
                "wall ms",
                "peak MiB",
                "softgl's wall advantage",
                "softgl's memory advantage",
            ]);
            for (imp, usages, failure) in self.one_shot {
                if let Some(f) = failure {
                    t.row([imp.label.clone(), format!("failed: {f}")]);
                    continue;
                }
                let w = walls(usages);
                let m = rss(usages);
                let (wm, mm) = (bench::median(&w), bench::median(&m));
                let lo = w.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = w.iter().copied().fold(0.0, f64::max);
                t.row([
                    imp.label.clone(),
                    wm.map_or("–".into(), |x| {
                        format!("{} ({}–{})", sig3(x), sig3(lo), sig3(hi))
                    }),
                    mm.map_or("–".into(), |x| format!("{x:.1}")),
                    match (wm, sg_wall) {
                        (Some(a), Some(b)) => ratio(a / b),
                        _ => "–".into(),
                    },
                    match (mm, sg_rss) {
                        (Some(a), Some(b)) => ratio(a / b),
                        _ => "–".into(),
                    },
                ]);
            }
            md.push_str(&t.render());
            md.push('\n');
        }

        let planned: Vec<_> = self.planned().collect();
        if !planned.is_empty() {
            md.push_str("## Not yet available\n\n");
            for (stem, title, needs) in planned {
                writeln!(
                    md,
                    "- {title} — not yet available (needs {needs}); becomes `c-tests/bench/{stem}.c`."
                )
                .unwrap();
            }
            md.push('\n');
        }

        md.push_str("## Run time against error\n\n");
        match plot_note {
            Some(n) => writeln!(md, "{n}\n").unwrap(),
            None => md.push_str(
                "![run time against error](runtime_vs_error.png)\n\nOne point per scene and \
                 implementation setting: x = ms/frame (log scale); left, y = max |Δ| over all \
                 channels in 8-bit steps; right, y = 100 − PSNR in dB (0 = identical to the \
                 reference).\n",
            ),
        }
        md
    }

    /// Planned scenes whose program does not exist yet (and, with `--only`,
    /// that were asked for).
    fn planned(&self) -> impl Iterator<Item = (&'static str, &'static str, &'static str)> + '_ {
        let dir = cprog::repo_root().join("c-tests").join("bench");
        PLANNED.iter().copied().filter(move |(stem, _, _)| {
            !dir.join(format!("{stem}.c")).exists()
                && self.config.only.as_ref().is_none_or(|o| o.contains(*stem))
        })
    }
}

/// One whole one-shot process: wall time from spawn to reap, its peak memory.
struct OneShot {
    wall_ms: f64,
    peak_mib: f64,
}

fn walls(u: &[OneShot]) -> Vec<f64> {
    u.iter().map(|u| u.wall_ms).collect()
}

fn rss(u: &[OneShot]) -> Vec<f64> {
    u.iter().map(|u| u.peak_mib).collect()
}

/// Mpx/s or Mtri/s from a scene's work lines and its time.
fn throughput(work: &BTreeMap<String, f64>, ms: f64) -> Option<String> {
    if let Some(&t) = work.get("triangles") {
        Some(format!("{} Mtri/s", sig3(t / ms / 1e3)))
    } else {
        work.get("pixels")
            .map(|&p| format!("{} Mpx/s", sig3(p / ms / 1e3)))
    }
}

/// A font for the plot's text: the first of a few usual system paths, or
/// what fontconfig names for sans-serif.
fn find_font() -> Option<Vec<u8>> {
    const PATHS: &[&str] = &[
        "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
        "/usr/share/fonts/TTF/DejaVuSans.ttf",
        "/usr/share/fonts/dejavu/DejaVuSans.ttf",
        "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
        "/usr/share/fonts/liberation/LiberationSans-Regular.ttf",
    ];
    for p in PATHS {
        if let Ok(b) = fs::read(p) {
            return Some(b);
        }
    }
    let out = std::process::Command::new("fc-match")
        .args(["-f", "%{file}", "sans-serif"])
        .output()
        .ok()?;
    let path = String::from_utf8_lossy(&out.stdout).trim().to_owned();
    if path.ends_with(".ttf") || path.ends_with(".otf") {
        fs::read(path).ok()
    } else {
        None
    }
}

/// Draws the run-time-against-error plot. Returns a note for the report
/// when the plot had to do without something (no points, no font).
fn plot(r: &Report, path: &Path) -> Result<Option<String>, String> {
    use plotters::prelude::*;

    struct Point {
        ms: f64,
        max: f64,
        psnr_gap: f64,
        scene: String,
        imp: usize,
    }
    // Every implementation and setting: the default ones, then softgl
    // under GL_FASTEST.
    let plotted: Vec<&Imp> = r.imps.iter().chain(r.fastest).collect();
    let mut points = Vec::new();
    for s in r.scenes {
        for (k, imp) in plotted.iter().enumerate() {
            let Some(c) = r.cell(&s.stem, imp) else {
                continue;
            };
            let (Some(ms), Some(e)) = (c.median_ms(), c.error) else {
                continue;
            };
            points.push(Point {
                ms,
                max: f64::from(e.max_any()),
                psnr_gap: if e.psnr_db.is_finite() {
                    (100.0 - e.psnr_db).max(0.0)
                } else {
                    0.0
                },
                scene: s.stem.clone(),
                imp: k,
            });
        }
        if let Some(ms) = r.ref_cells.get(&s.stem).and_then(Cell::median_ms) {
            points.push(Point {
                ms,
                max: 0.0,
                psnr_gap: 0.0,
                scene: s.stem.clone(),
                imp: plotted.len(),
            });
        }
    }
    if points.is_empty() {
        return Ok(Some(
            "No scene produced both a time and an error, so there is no plot.".into(),
        ));
    }
    let font = find_font();
    let text = match font {
        Some(bytes) => {
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok()
        }
        None => false,
    };

    let (w, h) = (1800u32, 800u32);
    let mut buf = vec![255u8; (w * h * 3) as usize];
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(23, 190, 207),
        RGBColor(214, 39, 40),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
    ];
    let mut labels: Vec<String> = plotted.iter().map(|i| i.label.clone()).collect();
    labels.push(r.reference.label.clone());
    let colour = |k: usize| {
        if k == plotted.len() {
            RGBColor(90, 90, 90)
        } else {
            palette[k % palette.len()]
        }
    };
    let lo = points.iter().map(|p| p.ms).fold(f64::INFINITY, f64::min) / 1.6;
    let hi = points.iter().map(|p| p.ms).fold(0.0, f64::max) * 1.6;
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        let (left, right) = root.split_horizontally(w / 2);
        type YOf = fn(&Point) -> f64;
        let panels: [(&DrawingArea<_, _>, &str, YOf); 2] = [
            (
                &left,
                "max |Δ| against the reference (8-bit steps, any channel)",
                |p| p.max,
            ),
            (
                &right,
                "100 − PSNR against the reference (dB; 0 = identical)",
                |p| p.psnr_gap,
            ),
        ];
        for (area, ylabel, y_of) in panels {
            let ymax = points.iter().map(y_of).fold(0.0, f64::max).max(4.0) * 1.3;
            let mut b = ChartBuilder::on(area);
            b.margin(20);
            if text {
                b.caption(
                    format!(
                        "run time against error, {}² (one point per scene and setting)",
                        r.config.size
                    ),
                    ("sans-serif", 20),
                )
                .x_label_area_size(45)
                .y_label_area_size(60);
            }
            let mut chart = b
                .build_cartesian_2d((lo..hi).log_scale(), -ymax * 0.03..ymax)
                .map_err(|e| e.to_string())?;
            let mut mesh = chart.configure_mesh();
            if text {
                mesh.x_desc("ms/frame (log scale)")
                    .y_desc(ylabel)
                    .label_style(("sans-serif", 14));
            } else {
                mesh.x_labels(0).y_labels(0);
            }
            mesh.draw().map_err(|e| e.to_string())?;
            for (k, label) in labels.iter().enumerate() {
                let c = colour(k);
                let series: Vec<(f64, f64)> = points
                    .iter()
                    .filter(|p| p.imp == k)
                    .map(|p| (p.ms, y_of(p)))
                    .collect();
                if series.is_empty() {
                    continue;
                }
                let drawn = chart
                    .draw_series(
                        series
                            .iter()
                            .map(|&(x, y)| Circle::new((x, y), 5, c.filled())),
                    )
                    .map_err(|e| e.to_string())?;
                if text {
                    drawn
                        .label(label.as_str())
                        .legend(move |(x, y)| Circle::new((x + 10, y), 5, c.filled()));
                }
            }
            if text {
                chart
                    .draw_series(points.iter().map(|p| {
                        // Upright text would pile up along y = 0; read upwards
                        // from just above each point instead.
                        EmptyElement::at((p.ms, y_of(p)))
                            + Text::new(
                                format!("  {}", p.scene),
                                (3, -4),
                                ("sans-serif", 11)
                                    .into_font()
                                    .transform(FontTransform::Rotate270)
                                    .color(&colour(p.imp)),
                            )
                    }))
                    .map_err(|e| e.to_string())?;
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperLeft)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .label_font(("sans-serif", 14))
                    .draw()
                    .map_err(|e| e.to_string())?;
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    let img = image::RgbImage::from_raw(w, h, buf).ok_or("plot buffer size")?;
    if let Some(parent) = path.parent() {
        fs::create_dir_all(parent).map_err(|e| e.to_string())?;
    }
    img.save_with_format(path, image::ImageFormat::Png)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(if text {
        None
    } else {
        Some(
            "![run time against error](runtime_vs_error.png)\n\nNo TrueType font was found \
             (DejaVu Sans or Liberation Sans, or `fc-match sans-serif`), so the plot has no \
             text: left, max |Δ| against ms/frame (log); right, 100 − PSNR."
                .into(),
        )
    })
}
