//! Real C programs against softgl, checked on pixels.
//!
//! - The lecture's blending programs (`c-tests/lecture/*.c`) are compiled with
//!   `cc -std=c99 -Wall -Wextra -Werror` against `include/` and
//!   `libsoftgl.so`, run, and their whole images compared exactly with images
//!   built here from the scene descriptions and the spec's blend arithmetic;
//!   every lecture program's picture is, pixel for pixel, its copy in
//!   `docs/images/` that the README shows.
//! - Differential: the same sources built against Mesa's libOSMesa agree with
//!   softgl within 1 per channel everywhere except on primitive edges (pixels
//!   whose 3x3 neighbourhood, in Mesa's image or softgl's, holds a step of more
//!   than 4 in some channel), and edge pixels that differ are at most 2% of
//!   the image; the counts are printed. Mesa runs as llvmpipe (and softpipe
//!   for the osdemo-style program).
//! - The Programming Guide gallery (`c-tests/guide/*.c`): each program's
//!   picture is checked on what it is meant to show and written as a PNG;
//!   every program draws the same bytes directly and from a display list
//!   (`GUIDE_USE_LIST=1`); against llvmpipe and softpipe, pixels more than
//!   2 steps apart are fewer than 0.1% of each image (the counts are
//!   printed).
//! - Drop-in: a binary linked against Debian's libOSMesa runs on softgl with
//!   only `LD_LIBRARY_PATH` set to `target/<profile>/`.
//! - PyOpenGL: `tests/python/pyopengl_blend.py` draws and reads back blended
//!   quads through PyOpenGL's OSMesa platform on softgl.
//!
//! Mesa and PyOpenGL tests print a notice and pass when those are not
//! installed, except under CI (`CI` set), where their absence fails.
//! A failed image comparison writes `expected.png`, `actual.png` and
//! `diff.png` under `target/<profile>/c-programs/<test>/<program>/`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use softgl_tools::blend::{self, Factor, Rgba};
use softgl_tools::cprog::{self, Link};
use softgl_tools::images::{self, at_gl, RgbaImage};

// ---------------------------------------------------------------- harness

fn lib_dir() -> PathBuf {
    static DIR: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    // Builds both libraries (a no-op for cargo when they are fresh), so that
    // `cargo test -p softgl` does not test a stale drop-in.
    DIR.get_or_init(|| cprog::libraries(true).map_err(|e| e.0))
        .clone()
        .unwrap_or_else(|e| panic!("softgl libraries: {e}"))
}

fn work_dir(test: &str) -> PathBuf {
    cprog::profile_dir()
        .expect("profile dir")
        .join("c-programs")
        .join(test)
}

fn source(rel: &str) -> PathBuf {
    cprog::repo_root().join("c-tests").join(rel)
}

fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "false" && v != "0")
}

/// Prints why a test is skipped; under CI a skip is a failure.
fn skip(test: &str, why: &str) {
    if in_ci() {
        panic!("{test}: {why} (CI requires it; .ci/run installs it)");
    }
    eprintln!("NOTICE: skipping {test}: {why}");
}

fn stem(src: &Path) -> String {
    src.file_stem().unwrap().to_string_lossy().into_owned()
}

/// Compiles `src` against `link` into the test's work dir and renders it.
fn render(test: &str, src: &Path, link: &Link, env: &[(&str, &str)]) -> cprog::Rendered {
    let dir = work_dir(test);
    let exe = cprog::compile(src, link, &dir).unwrap_or_else(|e| panic!("{test}: {e}"));
    let out = dir.join(link.name()).join(format!("{}.pam", stem(src)));
    cprog::render(&exe, &out, env).unwrap_or_else(|e| panic!("{test}: {e}"))
}

fn render_softgl(test: &str, rel: &str) -> RgbaImage {
    let r = render(test, &source(rel), &Link::Softgl(lib_dir()), &[]);
    let renderer = r.renderer.unwrap_or_default();
    assert!(
        renderer.contains("softgl"),
        "{rel} ran on {renderer:?}, not softgl"
    );
    r.image
}

fn check_exact(test: &str, rel: &str, expected: &RgbaImage, actual: &RgbaImage) {
    let dir = work_dir(test).join(stem(Path::new(rel)));
    if let Err(msg) = images::check(rel, expected, actual, 0, &dir) {
        panic!("{msg}");
    }
}

// ---------------------------------------------------------------- scene models

/// An axis-aligned rectangle in window coordinates, [x0, x1) x [y0, y1),
/// edges on pixel boundaries: it covers the pixels whose centres are inside.
#[derive(Clone, Copy)]
struct Rect {
    x0: u32,
    y0: u32,
    x1: u32,
    y1: u32,
}

impl Rect {
    const fn new(x0: u32, y0: u32, x1: u32, y1: u32) -> Self {
        Rect { x0, y0, x1, y1 }
    }
    fn covers(&self, x: u32, y: u32) -> bool {
        (self.x0..self.x1).contains(&x) && (self.y0..self.y1).contains(&y)
    }
}

/// A picture in GL window coordinates (y up), turned into an image at the end.
struct Canvas {
    w: u32,
    h: u32,
    px: Vec<Rgba>,
}

impl Canvas {
    fn new(w: u32, h: u32, clear: Rgba) -> Self {
        Canvas {
            w,
            h,
            px: vec![clear; (w * h) as usize],
        }
    }
    fn get(&self, x: u32, y: u32) -> Rgba {
        self.px[(y * self.w + x) as usize]
    }
    fn set(&mut self, x: u32, y: u32, c: Rgba) {
        self.px[(y * self.w + x) as usize] = c;
    }
    /// Draws `r` offset by `dx`, replacing (no blending) or blending.
    fn fill(&mut self, dx: u32, r: Rect, colour: Rgba, blend: Option<(Factor, Factor)>) {
        for y in r.y0..r.y1 {
            for x in r.x0..r.x1 {
                let dst = self.get(x + dx, y);
                let out = match blend {
                    None => colour,
                    Some((s, d)) => blend::blend(colour, dst, s, d),
                };
                self.set(x + dx, y, out);
            }
        }
    }
    fn image(&self) -> RgbaImage {
        RgbaImage::from_fn(self.w, self.h, |x, row| {
            image::Rgba(self.get(x, self.h - 1 - row))
        })
    }
}

const CLEAR: Rgba = [0, 0, 0, 0];
/// `lecture_quads.h`: the red quad (drawn first, far) and the green one.
const FIRST_QUAD: Rect = Rect::new(32, 32, 160, 160);
const SECOND_QUAD: Rect = Rect::new(96, 96, 224, 224);
/// glColor4f(1,0,0,0.5) and glColor4f(0,1,0,0.5) in 8 bits: 0.5 -> 128.
const RED_HALF: Rgba = [255, 0, 0, 128];
const GREEN_HALF: Rgba = [0, 255, 0, 128];

fn lecture_example(factors: (Factor, Factor)) -> RgbaImage {
    let mut c = Canvas::new(256, 256, CLEAR);
    c.fill(0, FIRST_QUAD, RED_HALF, None);
    c.fill(0, SECOND_QUAD, GREEN_HALF, Some(factors));
    c.image()
}

fn check_example(
    test: &str,
    rel: &str,
    factors: (Factor, Factor),
    overlap: Rgba,
    green_alone: Rgba,
) {
    let actual = render_softgl(test, rel);
    // The numbers the issue states, checked by name before the whole image.
    assert_eq!(at_gl(&actual, 128, 128), overlap, "{rel}: overlap pixel");
    assert_eq!(
        at_gl(&actual, 200, 200),
        green_alone,
        "{rel}: green quad alone"
    );
    assert_eq!(at_gl(&actual, 40, 40), RED_HALF, "{rel}: red quad alone");
    assert_eq!(at_gl(&actual, 10, 240), CLEAR, "{rel}: background");
    check_exact(test, rel, &lecture_example(factors), &actual);
}

// ---------------------------------------------------------------- lecture: blending examples

#[test]
fn blend_example1_one_one_overlap_is_255_255_0_255() {
    check_example(
        "blend_example1",
        "lecture/blend_example1.c",
        (Factor::One, Factor::One),
        [255, 255, 0, 255],
        [0, 255, 0, 128],
    );
}

#[test]
fn blend_example2_src_alpha_one_overlap_is_255_128_0_192() {
    check_example(
        "blend_example2",
        "lecture/blend_example2.c",
        (Factor::SrcAlpha, Factor::One),
        [255, 128, 0, 192],
        [0, 128, 0, 64],
    );
}

#[test]
fn blend_example3_src_alpha_one_minus_src_alpha_overlap_is_127_128_0_128() {
    check_example(
        "blend_example3",
        "lecture/blend_example3.c",
        (Factor::SrcAlpha, Factor::OneMinusSrcAlpha),
        [127, 128, 0, 128],
        [0, 128, 0, 64],
    );
}

#[test]
fn worked_integer_case_gives_exact_values_for_all_three_blend_functions() {
    let rel = "lecture/blend_worked_integer.c";
    let actual = render_softgl("worked_integer", rel);
    let dst = Rect::new(16, 16, 80, 80);
    let src = Rect::new(48, 48, 112, 112);
    let funcs = [
        (Factor::One, Factor::One),
        (Factor::SrcAlpha, Factor::One),
        (Factor::SrcAlpha, Factor::OneMinusSrcAlpha),
    ];
    let overlaps: [Rgba; 3] = [[255, 255, 0, 255], [255, 128, 0, 192], [127, 128, 0, 128]];
    let mut c = Canvas::new(384, 128, CLEAR);
    for (i, f) in funcs.iter().enumerate() {
        let dx = 128 * i as u32;
        c.fill(dx, dst, [255, 0, 0, 128], None);
        c.fill(dx, src, [0, 255, 0, 128], Some(*f));
        assert_eq!(
            at_gl(&actual, dx + 64, 64),
            overlaps[i],
            "panel {i} overlap"
        );
        // Both triangles of the strip meet on the diagonal: hit once only.
        for t in 0..64 {
            assert_eq!(
                at_gl(&actual, dx + 48 + t, 48 + t),
                c.get(dx + 48 + t, 48 + t),
                "panel {i} diagonal {t}"
            );
        }
    }
    check_exact("worked_integer", rel, &c.image(), &actual);
}

// ---------------------------------------------------------------- lecture: drawing order

/// `drawing_order.c`: panes of the window (window coordinates) and colours.
const PANES: [(Rect, Rgba); 4] = [
    (Rect::new(90, 40, 135, 90), [40, 90, 220, 128]),
    (Rect::new(135, 40, 180, 90), [200, 40, 160, 128]),
    (Rect::new(90, 90, 135, 140), [230, 200, 40, 128]),
    (Rect::new(135, 90, 180, 140), [40, 200, 180, 128]),
];
/// glClearColor(0.2, 0.2, 0.4, 1).
const DRAWING_ORDER_BACKGROUND: Rgba = [51, 51, 102, 255];

#[test]
fn drawing_order_window_first_hides_sphere_opaque_first_shows_it_through_glass() {
    let rel = "lecture/drawing_order.c";
    let actual = render_softgl("drawing_order", rel);
    assert_eq!(actual.dimensions(), (600, 200));
    let reference = |x: u32, y: u32| at_gl(&actual, x, y);

    // Panel 0 is the sphere alone: it must be there, centred, and be shaded.
    assert_eq!(reference(5, 5), DRAWING_ORDER_BACKGROUND, "background");
    let centre = reference(100, 100);
    assert_ne!(
        centre, DRAWING_ORDER_BACKGROUND,
        "the sphere covers the centre"
    );
    assert_eq!(centre[3], 255, "the sphere is opaque");
    assert_ne!(
        reference(75, 125),
        reference(125, 75),
        "the sphere is shaded"
    );

    // Panels 1 and 2 from panel 0: outside the window they are the sphere
    // panel; inside, window first shows glass over the background only, and
    // opaque first shows glass over the sphere.
    let mut expected = Canvas::new(600, 200, CLEAR);
    let mut sphere_behind_glass = 0;
    for y in 0..200 {
        for x in 0..200 {
            let behind = reference(x, y);
            expected.set(x, y, behind);
            let pane = PANES.iter().find(|(r, _)| r.covers(x, y));
            let (first, second) = match pane {
                None => (behind, behind),
                Some((_, glass)) => {
                    if behind != DRAWING_ORDER_BACKGROUND {
                        sphere_behind_glass += 1;
                    }
                    (
                        blend::over(*glass, DRAWING_ORDER_BACKGROUND),
                        blend::over(*glass, behind),
                    )
                }
            };
            expected.set(200 + x, y, first);
            expected.set(400 + x, y, second);
        }
    }
    assert!(
        sphere_behind_glass > 1000,
        "the window overlaps the sphere ({sphere_behind_glass} px)"
    );
    check_exact("drawing_order", rel, &expected.image(), &actual);
}

// ---------------------------------------------------------------- lecture: painter's algorithm

/// `painters_algorithm.c`'s quads: rectangle, eye z (larger is nearer), colour.
const PAINTER_QUADS: [(Rect, f32, Rgba); 4] = [
    (Rect::new(120, 88, 232, 200), 0.0, [40, 80, 230, 144]),
    (Rect::new(24, 24, 136, 136), -4.0, [230, 40, 40, 160]),
    (Rect::new(56, 120, 168, 232), 2.0, [240, 200, 40, 112]),
    (Rect::new(72, 56, 184, 168), -2.0, [40, 200, 60, 128]),
];

/// Draws the quads in `order` with depth test GL_LESS and source-over
/// blending: a fragment farther than what is already drawn there is lost.
fn painter_panel(c: &mut Canvas, dx: u32, order: &[usize]) {
    let mut nearest = vec![f32::NEG_INFINITY; 256 * 256];
    for &i in order {
        let (r, z, colour) = PAINTER_QUADS[i];
        for y in r.y0..r.y1 {
            for x in r.x0..r.x1 {
                let d = &mut nearest[(y * 256 + x) as usize];
                if z > *d {
                    *d = z;
                    let out = blend::over(colour, c.get(dx + x, y));
                    c.set(dx + x, y, out);
                }
            }
        }
    }
}

#[test]
fn painters_algorithm_back_to_front_shows_every_quad_front_to_back_loses_far_ones() {
    let rel = "lecture/painters_algorithm.c";
    let actual = render_softgl("painters_algorithm", rel);
    let mut far_first: Vec<usize> = (0..4).collect();
    far_first.sort_by(|a, b| PAINTER_QUADS[*a].1.total_cmp(&PAINTER_QUADS[*b].1));
    let near_first: Vec<usize> = far_first.iter().rev().copied().collect();
    let mut c = Canvas::new(512, 256, [255, 255, 255, 255]);
    painter_panel(&mut c, 0, &far_first);
    painter_panel(&mut c, 256, &near_first);

    // Where all of red, green and yellow overlap (x 72..136, y 120..136),
    // sorted drawing blends three layers; front to back keeps only yellow.
    let white = [255, 255, 255, 255];
    let three = blend::over(
        PAINTER_QUADS[2].2,
        blend::over(PAINTER_QUADS[3].2, blend::over(PAINTER_QUADS[1].2, white)),
    );
    assert_eq!(at_gl(&actual, 100, 128), three, "sorted: three layers");
    assert_eq!(
        at_gl(&actual, 256 + 100, 128),
        blend::over(PAINTER_QUADS[2].2, white),
        "front to back: nearest only"
    );
    check_exact("painters_algorithm", rel, &c.image(), &actual);
}

// ---------------------------------------------------------------- lecture: verbatim fragments

/// The slides' fragments each program must contain, whitespace aside.
const FRAGMENTS: &[(&str, &[&str])] = &[
    (
        "lecture/blend_example1.c",
        &[
            "glColor4f(1,0,0,0.5) ;\ndraw_quad() ;",
            "glEnable(GL_BLEND) ;\nglBlendFunc(GL_ONE, GL_ONE) ;",
            "glColor4f(0,1,0,0.5) ;\ndraw_quad() ;",
            "glDisable(GL_BLEND);",
        ],
    ),
    (
        "lecture/blend_example2.c",
        &[
            "glColor4f(1,0,0,0.5) ;\ndraw_quad() ;",
            "glEnable(GL_BLEND) ;",
            "glBlendFunc(GL_SRC_ALPHA, GL_ONE);",
            "glColor4f(0,1,0,0.5) ;\ndraw_quad() ;",
            "glDisable(GL_BLEND);",
        ],
    ),
    (
        "lecture/blend_example3.c",
        &[
            "glColor4f(1,0,0,0.5) ;\ndraw_quad() ;",
            "glEnable(GL_BLEND) ;",
            "glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);",
            "glColor4f(0,1,0,0.5) ;\ndraw_quad() ;",
            "glDisable(GL_BLEND);",
        ],
    ),
];

fn squeeze(s: &str) -> String {
    s.split_whitespace().collect()
}

#[test]
fn lecture_fragments_appear_verbatim_in_the_c_programs() {
    let lecture = cprog::repo_root().join("../shared/lecture-opengl-notes.md");
    let notes = std::fs::read_to_string(&lecture).ok().map(|s| squeeze(&s));
    if notes.is_none() {
        eprintln!(
            "NOTICE: {} not found; checking the C sources only",
            lecture.display()
        );
    }
    for (rel, fragments) in FRAGMENTS {
        let c = squeeze(&std::fs::read_to_string(source(rel)).unwrap());
        for f in *fragments {
            let f = squeeze(f);
            assert!(c.contains(&f), "{rel} lacks the slide's fragment {f}");
            if let Some(notes) = &notes {
                assert!(notes.contains(&f), "the lecture has no fragment {f}");
            }
        }
    }
}

// ---------------------------------------------------------------- lecture: the README's pictures

/// The README shows the lecture's pictures from `docs/images/`, as copies
/// of what `cargo run --release --bin lecture` writes: each program's
/// image, alpha set opaque as the command saves it, is that copy's pixels
/// exactly. (When a change moves a picture on purpose, the command's
/// output is copied over them.)
#[test]
fn every_lecture_picture_matches_its_copy_the_readme_shows() {
    let programs = cprog::lecture_programs().expect("lecture programs");
    assert!(programs.len() >= 10, "the lecture's programs: {}", programs.len());
    for src in programs {
        let name = stem(&src);
        let mut actual = render("readme_pictures", &src, &Link::Softgl(lib_dir()), &[]).image;
        for px in actual.pixels_mut() {
            px.0[3] = 255;
        }
        let copy = cprog::repo_root().join("docs").join("images").join(format!("{name}.png"));
        let expected = images::load_png(&copy).unwrap_or_else(|e| panic!("{}: {e}", copy.display()));
        let dir = work_dir("readme_pictures").join(&name);
        if let Err(msg) = images::check(&name, &expected, &actual, 0, &dir) {
            panic!("{msg} (docs/images/{name}.png is stale: copy out/lecture/{name}.png over it after `cargo run --release --bin lecture`)");
        }
    }
}

// ---------------------------------------------------------------- differential against Mesa

/// How far a neighbour may differ before a pixel counts as on an edge: the
/// scenes' smooth gradients change by well under this per pixel.
const EDGE_STEP: u8 = 4;

struct Differential {
    what: String,
    pixels: usize,
    edge_pixels: usize,
    differing: usize,
    differing_off_edges: usize,
    first_off_edge: Option<images::Mismatch>,
    beyond_two_steps: usize,
    written_to: Option<PathBuf>,
}

fn differential(test: &str, rel: &str, driver: &str) -> Option<Differential> {
    if !cprog::mesa_available() {
        skip(
            test,
            "Mesa's libOSMesa not found (pkg-config --exists osmesa failed)",
        );
        return None;
    }
    let src = source(rel);
    let softgl = render(test, &src, &Link::Softgl(lib_dir()), &[]);
    let mesa = render(test, &src, &Link::Mesa, &[("GALLIUM_DRIVER", driver)]);
    let mesa_renderer = mesa.renderer.clone().unwrap_or_default();
    assert!(
        !mesa_renderer.contains("softgl"),
        "the Mesa build ran on {mesa_renderer}"
    );
    assert_eq!(softgl.image.dimensions(), mesa.image.dimensions());
    // A primitive edge in either image: a point or line one rasterizer draws
    // a pixel away from the other's is an edge in both pictures.
    let edges: Vec<bool> = images::edge_mask(&mesa.image, EDGE_STEP)
        .into_iter()
        .zip(images::edge_mask(&softgl.image, EDGE_STEP))
        .map(|(a, b)| a || b)
        .collect();
    let all = images::compare(&mesa.image, &softgl.image, 1);
    let beyond_two = images::compare(&mesa.image, &softgl.image, 2);
    let off = images::compare_masked(&mesa.image, &softgl.image, 1, Some(&edges));
    let mut d = Differential {
        what: format!("{rel} vs Mesa {mesa_renderer}"),
        pixels: edges.len(),
        edge_pixels: edges.iter().filter(|e| **e).count(),
        differing: all.differing,
        differing_off_edges: off.differing,
        first_off_edge: off.first,
        beyond_two_steps: beyond_two.differing,
        written_to: None,
    };
    println!(
        "{}: {} of {} pixels differ by more than 1 ({} on the {} edge pixels, {} elsewhere; \
         {} by more than 2; largest difference {})",
        d.what,
        d.differing,
        d.pixels,
        d.differing - d.differing_off_edges,
        d.edge_pixels,
        d.differing_off_edges,
        d.beyond_two_steps,
        all.max_diff
    );
    if !d.acceptable() {
        let dir = work_dir(test).join(format!("{}-{driver}", stem(&src)));
        images::write_failure(&dir, &mesa.image, &softgl.image, 1);
        d.written_to = Some(dir);
    }
    Some(d)
}

impl Differential {
    /// Within 1 everywhere off edges, and edges differ on at most 2% of pixels.
    fn acceptable(&self) -> bool {
        self.differing_off_edges == 0 && self.differing * 50 <= self.pixels
    }

    /// The bound for textured and lit scenes: pixels more than 2 steps apart
    /// are fewer than 0.1% of the image (filtering, combiner and lighting
    /// precision differ between implementations by design, and blending
    /// several smooth layers compounds a step of rounding).
    fn acceptable_within_two_steps(&self) -> bool {
        self.beyond_two_steps * 1000 < self.pixels
    }

    fn assert_within_two_steps(&self) {
        assert!(
            self.acceptable_within_two_steps(),
            "{}: {} of {} pixels differ by more than 2 steps (the bound is 0.1%); Mesa's image is in {:?}",
            self.what,
            self.beyond_two_steps,
            self.pixels,
            self.written_to
        );
    }

    fn assert_acceptable(&self) {
        assert!(
            self.acceptable(),
            "{}: {} pixels off primitive edges differ by more than 1 (first, expected being \
             Mesa's: {:?}); {} of {} differ in all; Mesa's image is expected.png in {:?}",
            self.what,
            self.differing_off_edges,
            self.first_off_edge,
            self.differing,
            self.pixels,
            self.written_to
        );
    }
}

#[test]
fn differential_osdemo_style_program_matches_mesa_off_primitive_edges() {
    // Both of Mesa's software rasterizers, llvmpipe and softpipe.
    let rel = "mesa/osdemo_shapes.c";
    for driver in ["llvmpipe", "softpipe"] {
        match differential("differential_osdemo", rel, driver) {
            Some(d) => d.assert_acceptable(),
            None => return,
        }
    }
}

/// The mipmapped plane: level-of-detail arithmetic is where implementations
/// differ by design (§3.8.8 allows approximations of ρ). By default softgl
/// evaluates λ once per 2 × 2 pixel quad, as llvmpipe does (forward
/// differences, a logarithm linear between powers of two; see
/// `texture::lod::LodEvaluation`), so the bar is the issue's: fewer than
/// 0.1 % of pixels more than 2 steps from llvmpipe. softpipe, whose ρ is
/// the spec's cruder max-of-components bound, is reported beside it.
#[test]
fn differential_mipmapped_tilted_plane_differs_from_llvmpipe_beyond_two_steps_on_under_0_1_percent() {
    let rel = "mesa/mipmap_plane.c";
    let Some(d) = differential("differential_mipmap", rel, "llvmpipe") else { return };
    let src = source(rel);
    let lp = render("differential_mipmap", &src, &Link::Mesa, &[("GALLIUM_DRIVER", "llvmpipe")]);
    let sp = render("differential_mipmap", &src, &Link::Mesa, &[("GALLIUM_DRIVER", "softpipe")]);
    let mesa_spread = images::compare(&lp.image, &sp.image, 2).differing;
    println!(
        "{rel}: softgl vs llvmpipe {} pixels beyond 2 steps, softpipe vs llvmpipe {} (of {})",
        d.beyond_two_steps, mesa_spread, d.pixels
    );
    assert!(
        d.beyond_two_steps * 1000 < d.pixels,
        "{}: {} of {} pixels beyond 2 steps from llvmpipe (softpipe: {})",
        d.what,
        d.beyond_two_steps,
        d.pixels,
        mesa_spread
    );
}

#[test]
fn differential_lecture_programs_match_mesa_off_primitive_edges() {
    let programs = cprog::lecture_programs().unwrap();
    assert!(programs.len() >= 6, "lecture programs: {programs:?}");
    let mut results = Vec::new();
    for src in &programs {
        let rel = format!("lecture/{}.c", stem(src));
        match differential("differential_lecture", &rel, "llvmpipe") {
            Some(d) => results.push(d),
            None => return,
        }
    }
    for (src, d) in programs.iter().zip(&results) {
        let text = std::fs::read_to_string(src).unwrap();
        let textured_or_lit = text.contains("glTexImage2D") || text.contains("make_texture(") || text.contains("GL_LIGHTING");
        if textured_or_lit {
            d.assert_within_two_steps();
        } else {
            d.assert_acceptable();
        }
    }
}

/// The accumulation buffer program: jittered antialiasing, motion blur
/// with LOAD/MULT/ACCUM, and ADD with a scissored, masked RETURN, against
/// both of Mesa's rasterizers. Accumulation is exact arithmetic on the
/// colour buffer's values, so beyond edge placement the images agree.
#[test]
fn differential_accumulation_buffer_program_matches_mesa_off_primitive_edges() {
    for driver in ["llvmpipe", "softpipe"] {
        match differential("differential_accum", "guide/accum_blur.c", driver) {
            Some(d) => d.assert_acceptable(),
            None => return,
        }
    }
}

// ---------------------------------------------------------------- drop-in

/// `ldd` of `exe` with LD_LIBRARY_PATH=`dir`: the line resolving libOSMesa.
fn ldd_osmesa(exe: &Path, dir: &Path) -> String {
    let out = Command::new("ldd")
        .arg(exe)
        .env("LD_LIBRARY_PATH", dir)
        .output()
        .expect("ldd runs");
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .find(|l| l.contains("libOSMesa"))
        .unwrap_or("")
        .trim()
        .to_owned()
}

#[test]
fn drop_in_runs_binaries_linked_against_debian_libosmesa_on_softgl() {
    let test = "drop_in";
    if !cprog::mesa_available() {
        skip(
            test,
            "Mesa's libOSMesa not found (pkg-config --exists osmesa failed)",
        );
        return;
    }
    let libs = lib_dir();
    let libs_str = libs.to_str().expect("UTF-8 library path");
    let dir = work_dir(test);
    for rel in ["mesa/osdemo_shapes.c", "lecture/blend_example3.c"] {
        let src = source(rel);
        let exe = cprog::compile(&src, &Link::Mesa, &dir).unwrap_or_else(|e| panic!("{e}"));

        // Linked against Debian's library, which it loads by default...
        let system = ldd_osmesa(&exe, Path::new("/nonexistent"));
        assert!(
            system.contains("libOSMesa.so.8"),
            "{rel}: not linked against libOSMesa.so.8: {system}"
        );
        // ...and from the drop-in directory when LD_LIBRARY_PATH names it.
        let resolved = ldd_osmesa(&exe, &libs);
        assert!(
            resolved.contains(libs_str),
            "{rel}: ldd resolves {resolved:?}, not into {libs_str}"
        );

        let out = dir.join(format!("{}.dropin.pam", stem(&src)));
        let dropped = cprog::render(&exe, &out, &[("LD_LIBRARY_PATH", libs_str)])
            .unwrap_or_else(|e| panic!("{rel}: {e}"));
        let renderer = dropped.renderer.clone().unwrap_or_default();
        assert!(
            renderer.contains("softgl"),
            "{rel}: drop-in ran on {renderer:?}"
        );
        println!("{rel}: Mesa-linked binary with LD_LIBRARY_PATH={libs_str}: GL_RENDERER {renderer:?}; {resolved}");

        // The same pixels as the same source built against libsoftgl.so.
        let native = render(test, &src, &Link::Softgl(libs.clone()), &[]);
        check_exact(test, rel, &native.image, &dropped.image);
        if rel.ends_with("blend_example3.c") {
            assert_eq!(at_gl(&dropped.image, 128, 128), [127, 128, 0, 128]);
        }
    }
}

// ---------------------------------------------------------------- PyOpenGL

/// The first of `python3`, `/usr/bin/python3` that can import PyOpenGL.
fn python_with_pyopengl() -> Option<String> {
    ["python3", "/usr/bin/python3"]
        .into_iter()
        .map(str::to_owned)
        .find(|py| {
            Command::new(py)
                .args(["-c", "import OpenGL.GL"])
                .env("PYOPENGL_PLATFORM", "osmesa")
                .env("LD_LIBRARY_PATH", lib_dir())
                .output()
                .is_ok_and(|o| o.status.success())
        })
}

#[test]
fn pyopengl_osmesa_platform_draws_and_reads_back_blended_quads_on_softgl() {
    let test = "pyopengl";
    let Some(python) = python_with_pyopengl() else {
        skip(
            test,
            "no python3 here can import PyOpenGL (pip install PyOpenGL)",
        );
        return;
    };
    let libs = lib_dir();
    let script = cprog::repo_root().join("tests/python/pyopengl_blend.py");
    let out = Command::new(&python)
        .arg(&script)
        .args(["--renderer", "softgl", "--library-dir"])
        .arg(&libs)
        .env("PYOPENGL_PLATFORM", "osmesa")
        .env("LD_LIBRARY_PATH", &libs)
        .output()
        .expect("python runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    print!("{python} {}:\n{stdout}", script.display());
    assert!(
        out.status.success(),
        "{} failed ({}):\n{stdout}\n{}",
        script.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("ok: 3 blend panels exact"), "{stdout}");
}

// ---------------------------------------------------------------- lecture: texturing

/// Pixel (x, y) of a picture, y counted from the bottom as in GL.
fn gl_pixel(img: &RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, img.height() - 1 - y).0
}

#[test]
fn billboard_alpha_parts_show_the_sky_and_the_canopy_is_opaque_green() {
    let img = render_softgl("billboard", "lecture/billboard.c");
    // glColor3f(0.45, 0.65, 0.95) rounds to (115, 166, 242).
    let sky = [115, 166, 242, 255];
    for panel in 0..2 {
        let x0 = panel * 256;
        // Inside the billboard quad, beside the narrow top of the canopy:
        // alpha 0 there, so the alpha test (panel 1) discards it and
        // blending (panel 2) leaves the sky.
        assert_eq!(gl_pixel(&img, x0 + 60, 180), sky, "panel {}", panel + 1);
        let canopy = gl_pixel(&img, x0 + 128, 128);
        assert!(canopy[1] > 100 && canopy[0] < 40 && canopy[2] < 50, "panel {}: canopy {canopy:?}", panel + 1);
    }
    // Seen from the side the quad is a sliver: the middle of the panel,
    // left of it, is sky.
    assert_eq!(gl_pixel(&img, 512 + 90, 150), sky);
}

#[test]
fn textured_blending_mixes_the_green_quad_half_and_half_with_the_picture() {
    let img = render_softgl("texture_blend", "lecture/texture_blend.c");
    // The lower picture is drawn the same way in all three panels: outside
    // the overlap the panels agree exactly (invariance).
    for (x, y) in [(40, 40), (70, 90), (150, 50)] {
        let p = gl_pixel(&img, x, y);
        assert_eq!(p, gl_pixel(&img, 256 + x, y));
        assert_eq!(p, gl_pixel(&img, 512 + x, y));
        assert_eq!(p[3], 255);
    }
    // At the overlap's first column, panel 3's upper picture has alpha
    // about 1/255, so it shows the lower picture to within a step; panel 1
    // there is half green over half that picture.
    for y in [100, 120, 150] {
        let under = gl_pixel(&img, 512 + 96, y);
        let over = gl_pixel(&img, 96, y);
        for c in 0..3 {
            let green = if c == 1 { 255.0 } else { 0.0 };
            let want = (green + under[c] as f64) / 2.0;
            assert!((over[c] as f64 - want).abs() <= 2.0, "y {y} channel {c}: {over:?} over picture {under:?}");
        }
    }
}

// ---------------------------------------------------------------- threads

/// The same bytes for every thread count, and with the wide copies of the
/// span loops capped at AVX2 (`SOFTGL_SIMD=avx2`) or switched off
/// (`SOFTGL_SIMD=0`, see `softgl::cpu`): golden images must not depend on
/// the machine. And the same bytes on the generic path
/// (`SOFTGL_GENERIC=1`), where no fast path runs and no draw waits to
/// join the next (`softgl::vertex::pending`).
#[test]
fn every_program_renders_the_same_bytes_on_the_generic_path_for_any_thread_count_and_simd_width() {
    let mut programs = cprog::lecture_programs().unwrap();
    programs.push(source("mesa/osdemo_shapes.c"));
    programs.push(source("mesa/mipmap_plane.c"));
    programs.extend(cprog::guide_programs().unwrap());
    for src in &programs {
        let one = render("threads", src, &Link::Softgl(lib_dir()), &[("SOFTGL_THREADS", "1")]);
        for n in ["2", "3", "7"] {
            // Every batch on the threads, however small.
            let env = [("SOFTGL_THREADS", n), ("SOFTGL_THREAD_MIN_PIXELS", "0")];
            let many = render("threads", src, &Link::Softgl(lib_dir()), &env);
            let d = images::compare(&one.image, &many.image, 0);
            assert_eq!(d.differing, 0, "{}: {} pixels differ between 1 and {n} threads", stem(src), d.differing);
        }
        for simd in ["avx2", "0"] {
            let narrow = render("threads", src, &Link::Softgl(lib_dir()), &[("SOFTGL_THREADS", "1"), ("SOFTGL_SIMD", simd)]);
            let d = images::compare(&one.image, &narrow.image, 0);
            assert_eq!(d.differing, 0, "{}: {} pixels differ with SOFTGL_SIMD={simd}", stem(src), d.differing);
        }
        let generic = render("threads", src, &Link::Softgl(lib_dir()), &[("SOFTGL_THREADS", "1"), ("SOFTGL_GENERIC", "1")]);
        let d = images::compare(&one.image, &generic.image, 0);
        assert_eq!(d.differing, 0, "{}: {} pixels differ on the generic path", stem(src), d.differing);
    }
}

/// A process that has drawn on the crew's threads forks; parent and child
/// both draw again, on two threads for every batch, and get the first
/// frame's bytes. The child has none of the crew's threads, so work handed
/// to them would never run: it must draw with threads of its own.
#[test]
fn a_forked_child_draws_on_threads_of_its_own_and_gets_the_same_bytes() {
    let dir = work_dir("fork_after_threads");
    let exe = cprog::compile(&source("process/fork_after_threads.c"), &Link::Softgl(lib_dir()), &dir).unwrap_or_else(|e| panic!("{e}"));
    let env = [("SOFTGL_THREADS", "2"), ("SOFTGL_THREAD_MIN_PIXELS", "0")];
    let run = cprog::run(&exe, &[] as &[&str], &env).unwrap_or_else(|e| panic!("{e}"));
    assert!(run.stdout.contains("parent and child drew the same bytes"), "{}", run.stdout);
}

/// One 256 × 256 frame of the compiled bench scene `exe` (from `src`) under
/// `env`, kept in `dir` as `<scene>-<tag>.pam` (so both sides of a failed
/// comparison are on disk).
fn bench_frame(dir: &Path, exe: &Path, src: &Path, tag: &str, env: &[(&str, &str)]) -> RgbaImage {
    let out = dir.join(format!("{}-{tag}.pam", stem(src)));
    let _ = std::fs::remove_file(&out);
    let out_arg = out.to_string_lossy().into_owned();
    cprog::run(exe, &[out_arg.as_str(), "256", "256", "1", "0"], env).unwrap_or_else(|e| panic!("{}: {e}", stem(src)));
    images::read_netpbm(&out).unwrap_or_else(|e| panic!("{}: {e}", stem(src)))
}

/// Compiles every bench scene against softgl into the work dir `work` and
/// hands `check` its source and a [`bench_frame`] renderer for it.
fn for_each_bench_scene(work: &str, mut check: impl FnMut(&Path, &dyn Fn(&str, &[(&str, &str)]) -> RgbaImage)) {
    let dir = work_dir(work);
    let link = Link::Softgl(lib_dir());
    for src in cprog::bench_programs().unwrap() {
        let exe = cprog::compile(&src, &link, &dir).unwrap_or_else(|e| panic!("{e}"));
        check(&src, &|tag, env| bench_frame(&dir, &exe, &src, tag, env));
    }
}

/// The benchmark's scenes, which drive the specialised paths hardest, at
/// 256 × 256 (one frame): the generic path (`SOFTGL_GENERIC=1`: the generic
/// fragment path and samplers, and every triangle through the clipper), two
/// threads on every batch, and the span loops' AVX2 and baseline copies
/// (`SOFTGL_SIMD=avx2`, `SOFTGL_SIMD=0`) all give the bytes of the default
/// single-threaded run.
#[test]
fn every_bench_scene_renders_the_same_bytes_on_the_generic_path_on_two_threads_and_at_every_simd_width() {
    for_each_bench_scene("bench_identity", |src, frame| {
        let base = frame("base", &[("SOFTGL_THREADS", "1")]);
        let variants: [(&str, &[(&str, &str)]); 4] = [
            ("generic", &[("SOFTGL_THREADS", "1"), ("SOFTGL_GENERIC", "1")]),
            ("threads", &[("SOFTGL_THREADS", "2"), ("SOFTGL_THREAD_MIN_PIXELS", "0")]),
            ("avx2", &[("SOFTGL_THREADS", "1"), ("SOFTGL_SIMD", "avx2")]),
            ("scalar", &[("SOFTGL_THREADS", "1"), ("SOFTGL_SIMD", "0")]),
        ];
        for (tag, env) in variants {
            let d = images::compare(&base, &frame(tag, env), 0);
            assert_eq!(d.differing, 0, "{}: {} pixels differ with {tag}", stem(src), d.differing);
        }
    });
}

/// The bench scenes under `GL_PERSPECTIVE_CORRECTION_HINT` `GL_FASTEST`
/// (`BENCH_PERSPECTIVE_HINT=fastest`): the fixed-point texturing it allows
/// gives the same bytes on two threads and at every SIMD width, as every
/// path must. It is live on every textured scene (the textured fill, the
/// billboards, the DOT3 scene and the mipmapped plane differ from the
/// default somewhere) and changes nothing else. Where it does, no pixel of
/// the textured fill, the DOT3 scene or the mipmapped plane moves by more
/// than a step, and the billboards only at the few pixels whose alpha the
/// step moves across the alpha test's reference.
#[test]
fn every_bench_scene_under_gl_fastest_renders_the_same_bytes_on_two_threads_and_at_every_simd_width() {
    for_each_bench_scene("bench_fastest", |src, frame| {
        let hint = ("BENCH_PERSPECTIVE_HINT", "fastest");
        let base = frame("fastest", &[("SOFTGL_THREADS", "1"), hint]);
        let variants: [(&str, &[(&str, &str)]); 3] = [
            ("fastest-threads", &[("SOFTGL_THREADS", "2"), ("SOFTGL_THREAD_MIN_PIXELS", "0"), hint]),
            ("fastest-avx2", &[("SOFTGL_THREADS", "1"), ("SOFTGL_SIMD", "avx2"), hint]),
            ("fastest-scalar", &[("SOFTGL_THREADS", "1"), ("SOFTGL_SIMD", "0"), hint]),
        ];
        for (tag, env) in variants {
            let d = images::compare(&base, &frame(tag, env), 0);
            assert_eq!(d.differing, 0, "{}: {} pixels differ with {tag}", stem(src), d.differing);
        }
        let default = frame("default", &[("SOFTGL_THREADS", "1")]);
        let exact = images::compare(&default, &base, 0);
        let within = |steps| images::compare(&default, &base, steps).differing;
        match stem(src).as_str() {
            scene @ ("textured_fill" | "dot3_bump" | "mipmap_plane") => {
                assert!(exact.differing > 0, "{scene}: GL_FASTEST changed nothing");
                assert_eq!(within(1), 0, "{scene}: GL_FASTEST moved some pixel by more than a step");
            }
            "billboard" => {
                assert!(exact.differing > 0, "billboard: GL_FASTEST changed nothing");
                assert!(within(1) < 32, "billboard: {} pixels moved by more than a step", within(1));
            }
            other => assert_eq!(exact.differing, 0, "{other}: GL_FASTEST changed {} pixels", exact.differing),
        }
    });
}

/// The f64 reference mode (`SOFTGL_REFERENCE=1`) against the default at
/// 256 × 256: every stage computes in `f64` in both, so the scenes are the
/// same bytes, except where the default takes the one approximation the
/// reference does not: texture λ once per 2 × 2 quad. The mipmapped plane
/// shows it (its level boundaries move by at most a quad), and shows that
/// the mode is live.
#[test]
fn reference_mode_gives_the_default_bytes_except_where_lod_is_taken_per_quad() {
    for_each_bench_scene("bench_reference", |src, frame| {
        let base = frame("base", &[]);
        let reference = frame("reference", &[("SOFTGL_REFERENCE", "1")]);
        let d = images::compare(&base, &reference, 0);
        if stem(src) == "mipmap_plane" {
            let share = d.differing as f64 / (256.0 * 256.0);
            assert!(d.differing > 0, "mipmap_plane: the reference mode changed nothing");
            assert!(share < 0.25, "mipmap_plane: {:.1} % of pixels differ from the reference", 100.0 * share);
        } else {
            assert_eq!(d.differing, 0, "{}: {} pixels differ from the reference", stem(src), d.differing);
        }
    });
}

// ---------------------------------------------------------------- the Programming Guide gallery

/// Renders a gallery program (`c-tests/guide/`) on softgl, drawn directly
/// or, with `from_list`, from a display list (`GUIDE_USE_LIST=1`), and
/// checks that it says which. The direct picture is also written as
/// `<program>.png` in the test's work dir.
fn render_guide(test: &str, rel: &str, from_list: bool) -> cprog::Rendered {
    let env: &[(&str, &str)] = if from_list { &[("GUIDE_USE_LIST", "1")] } else { &[] };
    let r = render(test, &source(rel), &Link::Softgl(lib_dir()), env);
    let renderer = r.renderer.clone().unwrap_or_default();
    assert!(renderer.contains("softgl"), "{rel} ran on {renderer:?}, not softgl");
    let frame = if from_list { "frame: display list" } else { "frame: direct" };
    assert!(r.stdout.lines().any(|l| l == frame), "{rel} did not print {frame:?}:\n{}", r.stdout);
    if !from_list {
        let png = work_dir(test).join(format!("{}.png", stem(Path::new(rel))));
        images::save_png(&r.image, &png).unwrap();
        println!("{rel}: {}", png.display());
    }
    r
}

/// What a gallery program printed besides its renderer and frame lines.
fn printed(stdout: &str) -> String {
    stdout
        .lines()
        .filter(|l| !l.starts_with("renderer:") && !l.starts_with("frame:"))
        .map(|l| format!("{l}\n"))
        .collect()
}

fn gallery() -> Vec<String> {
    let programs = cprog::guide_programs().unwrap();
    assert!(!programs.is_empty(), "no programs in c-tests/guide");
    programs.iter().map(|src| format!("guide/{}.c", stem(src))).collect()
}

fn brightness(p: [u8; 4]) -> u32 {
    p[..3].iter().map(|&c| u32::from(c)).sum()
}

#[test]
fn bezier_surface_is_drawn_by_eval_mesh2_and_lit_smoothly_through_auto_normal() {
    let r = render_guide("bezier_surface", "guide/bezier_surface.c", false);
    assert!(r.stdout.contains("order: 4 x 4"), "{}", r.stdout);
    let img = r.image;
    // Corners are background; the middle is the surface.
    for (x, y) in [(0, 0), (255, 0), (0, 255), (255, 255)] {
        assert_eq!(at_gl(&img, x, y), [0, 0, 0, 0], "corner ({x}, {y})");
    }
    let surface: Vec<[u8; 4]> = img.pixels().map(|p| p.0).filter(|p| p[..3] != [0, 0, 0]).collect();
    assert!(surface.len() > 10_000, "the surface covers {} pixels", surface.len());
    // A grey material under a white light: grey pixels, with many shades
    // (normals vary smoothly) and a specular highlight.
    assert!(surface.iter().all(|p| p[0] == p[1] && p[1] == p[2]), "non-grey surface pixel");
    let mut shades: Vec<u8> = surface.iter().map(|p| p[0]).collect();
    shades.sort_unstable();
    shades.dedup();
    assert!(shades.len() > 60, "{} shades", shades.len());
    assert!(*shades.last().unwrap() > 220, "no highlight: brightest {}", shades.last().unwrap());
}

#[test]
fn picking_program_prints_the_hit_records_of_the_squares_under_the_cursor() {
    let r = render_guide("pick_squares", "guide/pick_squares.c", false);
    let want = "\
pick 60 60: hits = 2
 number of names for hit = 1
  z1 is 0.25; z2 is 0.25
  the name is 1
 number of names for hit = 1
  z1 is 0.625; z2 is 0.625
  the name is 2
pick 90 30: hits = 1
 number of names for hit = 1
  z1 is 0.5; z2 is 0.5
  the name is 3
pick 4 120: hits = 0
";
    assert_eq!(printed(&r.stdout), want);
    // Selection drew nothing: the picture is the render pass alone. The
    // nearer red square (window z 0.25) covers the green one (0.625).
    // Its red is 0.9f = 0.89999997615…, and 255 times that is 229.4999939…:
    // level 229 (an f32 product would round it to the tie 229.5 and give 230).
    let img = r.image;
    assert_eq!(at_gl(&img, 60, 60), [229, 51, 51, 255]);
    assert_eq!(at_gl(&img, 100, 100), [51, 204, 77, 255]);
    assert_eq!(at_gl(&img, 4, 120), [255, 255, 255, 255]);
}

#[test]
fn materials_grid_shows_white_highlights_only_with_specular_and_ambient_and_emission_on_the_dark_side() {
    let img = render_guide("materials", "guide/materials.c", false).image;
    assert_eq!(img.dimensions(), (320, 240));
    // glOrtho(0, 8, 0, 6): sphere (col, row) is centred at 40 + 80 col,
    // 40 + 80 row, radius 32 pixels. LIGHT0 comes from (-1, 1, 1), so with
    // the infinite viewer its highlight is where the normal is the half
    // vector (-0.325, 0.325, 0.888): 10 pixels up and left of the centre.
    // Down and right, where the normal is about (0.56, -0.56, 0.6), LIGHT0
    // does not reach.
    let at = |col: u32, row: u32, dx: i32, dy: i32| {
        at_gl(&img, (40 + 80 * col as i32 + dx) as u32, (40 + 80 * row as i32 + dy) as u32)
    };
    for row in 0..3 {
        for col in 0..4 {
            let (lit, dark) = (at(col, row, -10, 10), at(col, row, 18, -18));
            assert!(
                brightness(lit) > brightness(dark) + 150,
                "sphere ({col}, {row}): highlight {lit:?} not brighter than the unlit side {dark:?}"
            );
            let specular = col == 1 || col == 2;
            let whitest = *lit[..3].iter().min().unwrap();
            assert_eq!(whitest >= 230, specular, "sphere ({col}, {row}): highlight {lit:?}");
        }
        assert_eq!(at(0, row, 39, 39), [0, 26, 26, 255], "background beside row {row}");
    }
    // Ambient reflectance shows on the unlit side: none, grey, warm yellow.
    let dark = |row| at(0, row, 18, -18);
    assert!(dark(1)[0] >= dark(0)[0] + 30, "grey ambient: {:?} over {:?}", dark(1), dark(0));
    assert!(dark(2)[0] >= dark(1)[0] + 10, "warm ambient: {:?} over {:?}", dark(2), dark(1));
    assert!(dark(2)[2] < dark(1)[2], "warm ambient has less blue: {:?} vs {:?}", dark(2), dark(1));
    // Emission (0.35, 0.1, 0.1) adds its red, 89 levels, there too.
    for row in 0..3 {
        let glow = at(3, row, 18, -18)[0] as i32 - dark(row)[0] as i32;
        assert!((87..=92).contains(&glow), "row {row}: emission adds {glow} red");
    }
}

#[test]
fn spotlight_lights_a_pool_at_its_centre_and_leaves_the_floor_outside_the_cone_ambient() {
    let img = render_guide("spotlight", "guide/spotlight.c", false).image;
    // Outside the cone the floor has the global ambient alone:
    // 0.15 x (0.6, 0.6, 0.7) = (22.95, 22.95, 26.775) in levels.
    let ambient = [23, 23, 27, 255];
    for (x, y) in [(10, 128), (245, 128), (128, 10), (20, 20)] {
        assert_eq!(at_gl(&img, x, y), ambient, "floor outside the cone at ({x}, {y})");
    }
    // The pool's centre is the picture's centre: directly under the light,
    // 3 units away, diffuse 0.7 x attenuation 1 / 0.88 over the ambient.
    let centre = at_gl(&img, 128, 128);
    assert!(centre[0] > 200, "pool centre {centre:?}");
    // It fades towards the rim.
    let across: Vec<u32> = [128, 148, 168, 188, 208].iter().map(|&x| brightness(at_gl(&img, x, 128))).collect();
    assert!(across.windows(2).all(|w| w[0] > w[1]), "brightness across the pool {across:?}");
    // The brightest pixel lies in the pool.
    let (bx, by) = (0..256u32)
        .flat_map(|y| (0..256u32).map(move |x| (x, y)))
        .max_by_key(|&(x, y)| brightness(at_gl(&img, x, y)))
        .unwrap();
    let (dx, dy) = (bx as i32 - 128, by as i32 - 128);
    assert!(dx * dx + dy * dy < 40 * 40, "brightest pixel at ({bx}, {by})");
}

/// `fog.c`'s fog: the factor f of GL 1.5 section 3.10 for band `k` at c.
fn fog_factor(band: usize, c: f64) -> f64 {
    let f = match band {
        1 => (14.0 - c) / (14.0 - 2.0),
        2 => (-0.15 * c).exp(),
        3 => (-(0.12 * c) * (0.12 * c)).exp(),
        _ => unreachable!(),
    };
    f.clamp(0.0, 1.0)
}

#[test]
fn fogged_spheres_take_the_fog_colour_by_their_depth_or_fog_coordinate() {
    let img = render_guide("fog", "guide/fog.c", false).image;
    assert_eq!(img.dimensions(), (320, 400));
    let fog: [f64; 3] = [0.55f32, 0.6, 0.7].map(|c| f64::from(c) * 255.0);
    // Band k is 80 rows, the first at the top; sphere i's centre projects
    // to x = 40 + 48 i on the band's middle row; it is 3 + 2 i away, with
    // radius 0.25.
    let at = |k: usize, i: usize| at_gl(&img, 40 + 48 * i as u32, 80 * (4 - k as u32) + 40);
    let mix = |f: f64, c: u8, ch: usize| f * f64::from(c) + (1.0 - f) * fog[ch];
    let off_fog = |p: [u8; 4]| (0..3).map(|ch| (f64::from(p[ch]) - fog[ch]).abs()).fold(0.0, f64::max);
    assert_eq!(at_gl(&img, 2, 2), [140, 153, 178, 255], "background is the fog colour");
    for i in 0..6 {
        let reference = at(0, i);
        assert!(off_fog(reference) > 60.0, "sphere {i} unfogged {reference:?}");
        let z = 3.0 + 2.0 * i as f64;
        for k in 1..4 {
            // The fragment at the centre is between z - r and z away.
            let (near, far) = (fog_factor(k, z - 0.25), fog_factor(k, z));
            let p = at(k, i);
            for ch in 0..3 {
                let (a, b) = (mix(far, reference[ch], ch), mix(near, reference[ch], ch));
                let v = f64::from(p[ch]);
                assert!(
                    v >= a.min(b) - 1.5 && v <= a.max(b) + 1.5,
                    "band {k}, sphere {i}: {p:?} from {reference:?}, channel {ch} outside [{a:.1}, {b:.1}]"
                );
            }
        }
        // The fog coordinate 2 i with GL_LINEAR from 0 to 10: f = 1 - i/5.
        let p = at(4, i);
        let f = 1.0 - i as f64 / 5.0;
        for ch in 0..3 {
            let want = mix(f, reference[ch], ch);
            assert!((f64::from(p[ch]) - want).abs() <= 1.0, "fog coordinate, sphere {i}: {p:?}, want {want:.1} in channel {ch}");
        }
    }
    // The farthest spheres are nearly fog: within a sixth of the way back.
    for k in 1..4 {
        assert!(off_fog(at(k, 5)) < off_fog(at(0, 5)) / 6.0, "band {k}: far sphere {:?}", at(k, 5));
    }
}

#[test]
fn list_scene_draws_towers_in_the_materials_and_places_its_state_lists_leave_behind() {
    let r = render_guide("list_scene", "guide/list_scene.c", false);
    assert_eq!(printed(&r.stdout), "diffuse after the lists: 0.90 0.70 0.20\n");
    let img = r.image;
    // Front faces of the four towers' lowest blocks, left to right, each
    // drawn in the material list called before it, STEP lists apart.
    let (red, green, blue) = (at_gl(&img, 40, 100), at_gl(&img, 120, 95), at_gl(&img, 190, 85));
    assert!(red[0] > 3 * red[1] && red[0] > 3 * red[2], "red tower {red:?}");
    assert!(green[1] > 2 * green[0] && green[1] > 2 * green[2], "green tower {green:?}");
    assert!(blue[2] > 2 * blue[0] && blue[2] > 2 * blue[1], "blue tower {blue:?}");
    let (gold_front, gold_top) = (at_gl(&img, 265, 60), at_gl(&img, 260, 80));
    for gold in [gold_front, gold_top] {
        assert!(gold[0] > gold[1] && gold[1] > 2 * gold[2], "gold tower {gold:?}");
    }
    // Directional lights and an infinite viewer: one colour per face, and
    // the top, facing the key light, is brighter than the front.
    assert_eq!(at_gl(&img, 55, 100), red, "one colour across the red front face");
    assert!(brightness(gold_top) > brightness(gold_front) + 100, "top {gold_top:?}, front {gold_front:?}");
    let ground = at_gl(&img, 20, 100);
    assert!(ground[0] == ground[1] && ground[2].abs_diff(ground[0]) <= 3, "grey ground {ground:?}");
    assert_eq!(at_gl(&img, 300, 200), [229, 229, 217, 255], "background");
}

/// The glyphs of `bitmap_text.c`'s font, read from its source: each
/// `{'c', {"row", ... 8 rows}}`, top row first, '#' a set bit.
fn bitmap_font(source_text: &str) -> Vec<(char, Vec<String>)> {
    let mut font = Vec::new();
    let mut rest = source_text;
    while let Some(at) = rest.find("{'") {
        let c = rest[at + 2..].chars().next().unwrap();
        rest = &rest[at + 4..];
        let mut rows = Vec::new();
        while rows.len() < 8 {
            let open = rest.find('"').expect("glyph row");
            let close = open + 1 + rest[open + 1..].find('"').unwrap();
            rows.push(rest[open + 1..close].to_owned());
            rest = &rest[close + 1..];
        }
        font.push((c, rows));
    }
    font
}

#[test]
fn bitmap_text_sets_exactly_the_font_bits_in_the_raster_colour_and_leaves_the_rest_background() {
    let rel = "guide/bitmap_text.c";
    let font = bitmap_font(&std::fs::read_to_string(source(rel)).unwrap());
    assert!(font.len() >= 12, "{} glyphs", font.len());
    let img = render_guide("bitmap_text", rel, false).image;
    // glClearColor(0, 0, 0.2, 1); the colours current at glRasterPos2i.
    let mut c = Canvas::new(128, 48, [0, 0, 51, 255]);
    for (text, x0, y0, colour) in [("SOFTGL", 8, 28, [255, 204, 51, 255]), ("BITMAP FONT", 8, 8, [102, 153, 255, 255])] {
        for (i, ch) in text.chars().enumerate() {
            let (_, rows) = font.iter().find(|(g, _)| *g == ch).unwrap_or_else(|| panic!("no glyph {ch:?}"));
            for (t, row) in rows.iter().enumerate() {
                for (col, bit) in row.chars().enumerate() {
                    if bit == '#' {
                        c.set(x0 + 10 * i as u32 + col as u32, y0 + 7 - t as u32, colour);
                    }
                }
            }
        }
    }
    // The top of the S: a gap at its left, then five set bits.
    assert_eq!(at_gl(&img, 8, 35), [0, 0, 51, 255]);
    assert_eq!(at_gl(&img, 9, 35), [255, 204, 51, 255]);
    // The B's upright, in the second line's colour.
    assert_eq!(at_gl(&img, 8, 10), [102, 153, 255, 255]);
    check_exact("bitmap_text", rel, &c.image(), &img);
}

#[test]
fn every_gallery_program_renders_the_same_bytes_drawn_directly_and_from_a_display_list() {
    for rel in gallery() {
        let direct = render_guide("gallery_lists", &rel, false);
        let listed = render_guide("gallery_lists", &rel, true);
        assert_eq!(printed(&direct.stdout), printed(&listed.stdout), "{rel}: output differs");
        let d = images::compare(&direct.image, &listed.image, 0);
        println!("{rel}: {} of {} pixels differ between direct and display-list drawing", d.differing, direct.image.len() / 4);
        assert_eq!(d.differing, 0, "{rel}: {} pixels differ between direct and display-list drawing", d.differing);
    }
}

#[test]
fn differential_gallery_programs_differ_from_llvmpipe_and_softpipe_beyond_two_steps_on_under_0_1_percent() {
    let mut table = Vec::new();
    for rel in gallery() {
        for driver in ["llvmpipe", "softpipe"] {
            let Some(d) = differential("differential_gallery", &rel, driver) else { return };
            table.push((rel.clone(), driver, d));
        }
    }
    println!("pixels more than 2 steps from Mesa (the bound is 0.1% of the image):");
    for (rel, driver, d) in &table {
        println!("  {rel:28} {driver:9} {:5} of {:6} ({:.3}%)", d.beyond_two_steps, d.pixels, 100.0 * d.beyond_two_steps as f64 / d.pixels as f64);
    }
    for (_, _, d) in &table {
        d.assert_within_two_steps();
    }
}
