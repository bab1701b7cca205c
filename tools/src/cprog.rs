//! Building and running C programs against softgl or Mesa.
//!
//! Contract:
//! - [`repo_root`] is the workspace root (the parent of `tools/`).
//! - [`profile_dir`] is `target/<profile>/` of the running executable (a
//!   test binary in `deps/` or a binary such as `lecture`): the directory
//!   that holds `libsoftgl.so` and the drop-in `libOSMesa.so.8`.
//! - [`build_libraries`] runs `cargo build -p softgl -p softgl-osmesa` for
//!   that profile and target directory (`$CARGO` if set, else `cargo`);
//!   [`libraries`] returns the directory once both libraries are in it.
//! - [`compile`] builds one C file with the system `cc`, `-std=c99 -Wall
//!   -Wextra -Werror`, either against `include/` and `libsoftgl.so` (with an
//!   rpath, so the binary runs as is) or against Mesa's libOSMesa through
//!   `pkg-config osmesa` and the system headers.
//! - [`run`] runs a binary with extra environment variables and returns its
//!   output; a non-zero exit is an [`Error`] carrying stdout and stderr.
//!   `LD_LIBRARY_PATH` is removed from the inherited environment (cargo sets
//!   it to `target/<profile>/` for tests, which would silently turn a
//!   Mesa-linked binary into a softgl one); pass it in `env` to set it.
//!   [`render`] runs a program that takes an output path, then reads the
//!   PAM/PPM image it wrote and the renderer name it printed.
//!   [`run_measured`] is [`run`] that also returns the process's wall time
//!   and peak resident memory (`wait4` on its pid).
//! - [`bench_programs`] lists the benchmark scenes, `c-tests/bench/*.c`;
//!   [`guide_programs`] the Programming Guide gallery, `c-tests/guide/*.c`.

use std::ffi::OsStr;
use std::fmt;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::images::{self, RgbaImage};

/// A failed step: what was attempted and what the tools said.
#[derive(Debug)]
pub struct Error(pub String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

impl From<images::ImageError> for Error {
    fn from(e: images::ImageError) -> Self {
        Error(e.0)
    }
}

/// Result of this module's steps.
pub type Result<T> = std::result::Result<T, Error>;

/// The workspace root: the directory above this crate's manifest.
pub fn repo_root() -> PathBuf {
    let tools = Path::new(env!("CARGO_MANIFEST_DIR"));
    tools.parent().unwrap_or(tools).to_path_buf()
}

/// `target/<profile>/` of the running executable.
pub fn profile_dir() -> Result<PathBuf> {
    let exe = std::env::current_exe().map_err(|e| Error(format!("current_exe: {e}")))?;
    let mut dir = exe
        .parent()
        .ok_or_else(|| Error(format!("{} has no parent", exe.display())))?
        .to_path_buf();
    if matches!(
        dir.file_name().and_then(OsStr::to_str),
        Some("deps" | "examples")
    ) {
        dir.pop();
    }
    Ok(dir)
}

/// The file name cargo gives softgl's C ABI library.
pub const SOFTGL_LIB: &str = "libsoftgl.so";
/// The drop-in's SONAME, the name programs linked against libOSMesa load.
pub const DROP_IN_LIB: &str = "libOSMesa.so.8";

fn describe(cmd: &Command) -> String {
    let mut s = cmd.get_program().to_string_lossy().into_owned();
    for a in cmd.get_args() {
        s.push(' ');
        s.push_str(&a.to_string_lossy());
    }
    s
}

fn output_of(cmd: &mut Command) -> Result<Output> {
    cmd.output()
        .map_err(|e| Error(format!("cannot run `{}`: {e}", describe(cmd))))
}

fn failure(cmd: &Command, out: &Output) -> Error {
    Error(format!(
        "`{}` failed ({})\n--- stdout\n{}--- stderr\n{}",
        describe(cmd),
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    ))
}

/// Builds `libsoftgl.so` and the drop-in `libOSMesa.so` for the profile and
/// target directory that `profile_dir` belongs to.
pub fn build_libraries(profile_dir: &Path) -> Result<()> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let profile = profile_dir
        .file_name()
        .and_then(OsStr::to_str)
        .ok_or_else(|| Error(format!("no profile in {}", profile_dir.display())))?;
    let target_dir = profile_dir
        .parent()
        .ok_or_else(|| Error(format!("no target dir above {}", profile_dir.display())))?;
    let mut cmd = Command::new(cargo);
    cmd.current_dir(repo_root())
        .args(["build", "-p", "softgl", "-p", "softgl-osmesa"])
        .arg("--target-dir")
        .arg(target_dir);
    match profile {
        "debug" => {}
        "release" => {
            cmd.arg("--release");
        }
        other => {
            cmd.args(["--profile", other]);
        }
    }
    // Let cargo's progress reach the terminal; only the status matters here.
    let status = cmd
        .status()
        .map_err(|e| Error(format!("cannot run `{}`: {e}", describe(&cmd))))?;
    if !status.success() {
        return Err(Error(format!("`{}` failed ({status})", describe(&cmd))));
    }
    Ok(())
}

/// The directory holding `libsoftgl.so` and `libOSMesa.so.8` for the running
/// executable's profile, building them first when `build` is true or when
/// either is missing.
pub fn libraries(build: bool) -> Result<PathBuf> {
    let dir = profile_dir()?;
    let present = |d: &Path| d.join(SOFTGL_LIB).exists() && d.join(DROP_IN_LIB).exists();
    if build || !present(&dir) {
        build_libraries(&dir)?;
    }
    if !present(&dir) {
        return Err(Error(format!(
            "{} or {} missing from {} after building",
            SOFTGL_LIB,
            DROP_IN_LIB,
            dir.display()
        )));
    }
    Ok(dir)
}

/// What a C program is compiled and linked against.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Link {
    /// `-I<root>/include`, `-L<dir> -lsoftgl -Wl,-rpath,<dir>`.
    Softgl(PathBuf),
    /// Mesa's headers and libOSMesa, as `pkg-config osmesa` gives them.
    Mesa,
}

impl Link {
    /// A short name for directories and messages: `softgl` or `mesa`.
    pub fn name(&self) -> &'static str {
        match self {
            Link::Softgl(_) => "softgl",
            Link::Mesa => "mesa",
        }
    }
}

/// Whether Mesa's libOSMesa and its pkg-config file are installed.
pub fn mesa_available() -> bool {
    Command::new("pkg-config")
        .args(["--exists", "osmesa"])
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

fn pkg_config(flag: &str) -> Result<Vec<String>> {
    let mut cmd = Command::new("pkg-config");
    cmd.args([flag, "osmesa"]);
    let out = output_of(&mut cmd)?;
    if !out.status.success() {
        return Err(failure(&cmd, &out));
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .map(str::to_owned)
        .collect())
}

/// The flags every C program is held to.
pub const CFLAGS: &[&str] = &["-std=c99", "-Wall", "-Wextra", "-Werror"];

/// Compiles `source` into `out_dir/<link name>/<file stem>` and returns the
/// binary's path. Warnings are errors.
pub fn compile(source: &Path, link: &Link, out_dir: &Path) -> Result<PathBuf> {
    let stem = source
        .file_stem()
        .ok_or_else(|| Error(format!("{} has no file name", source.display())))?;
    let dir = out_dir.join(link.name());
    fs::create_dir_all(&dir).map_err(|e| Error(format!("{}: {e}", dir.display())))?;
    let exe = dir.join(stem);
    let mut cmd = Command::new("cc");
    cmd.args(CFLAGS);
    match link {
        Link::Softgl(lib_dir) => {
            cmd.arg("-I").arg(repo_root().join("include"));
            cmd.arg(source).arg("-o").arg(&exe);
            cmd.arg("-L").arg(lib_dir).arg("-lsoftgl");
            let mut rpath = std::ffi::OsString::from("-Wl,-rpath,");
            rpath.push(lib_dir);
            cmd.arg(rpath);
        }
        Link::Mesa => {
            cmd.args(pkg_config("--cflags")?);
            cmd.arg(source).arg("-o").arg(&exe);
            cmd.args(pkg_config("--libs")?);
        }
    }
    cmd.arg("-lm");
    let out = output_of(&mut cmd)?;
    if !out.status.success() || !out.stderr.is_empty() {
        return Err(failure(&cmd, &out));
    }
    Ok(exe)
}

/// What a finished program printed.
#[derive(Clone, Debug)]
pub struct Run {
    pub stdout: String,
    pub stderr: String,
}

/// The command [`run`] and [`run_measured`] start: `exe args`, the inherited
/// environment less `LD_LIBRARY_PATH`, plus `env`.
fn program<S: AsRef<OsStr>>(exe: &Path, args: &[S], env: &[(&str, &str)]) -> Command {
    let mut cmd = Command::new(exe);
    cmd.args(args).env_remove("LD_LIBRARY_PATH");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd
}

/// Runs `exe` with `args`, adding `env` to the inherited environment less
/// `LD_LIBRARY_PATH`. A non-zero exit is an error carrying the program's
/// output.
pub fn run<S: AsRef<OsStr>>(exe: &Path, args: &[S], env: &[(&str, &str)]) -> Result<Run> {
    let mut cmd = program(exe, args, env);
    let out = output_of(&mut cmd)?;
    if !out.status.success() {
        return Err(failure(&cmd, &out));
    }
    Ok(Run {
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    })
}

/// What the kernel counted for one finished process.
#[derive(Clone, Copy, Debug)]
pub struct Usage {
    /// From just before the process was started to just after it was reaped.
    pub wall: std::time::Duration,
    /// Its peak resident set size (`ru_maxrss` from `wait4`), in KiB. On
    /// Linux this is never below this (the parent) process's own peak at the
    /// time of the spawn: `exec` folds the high-water mark of the memory it
    /// replaces — the parent's, shared until then — into the child's. A
    /// program that wants its own peak reads `VmHWM` itself.
    pub max_rss_kib: u64,
}

/// [`run`], and what the process cost: its wall time and its own peak
/// resident memory. The child is reaped with `wait4` on its pid, so the
/// usage is that process's alone, whatever else this process has run.
pub fn run_measured<S: AsRef<OsStr>>(
    exe: &Path,
    args: &[S],
    env: &[(&str, &str)],
) -> Result<(Run, Usage)> {
    use std::io::Read;
    use std::process::Stdio;

    let mut cmd = program(exe, args, env);
    cmd.stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let start = std::time::Instant::now();
    let mut child = cmd
        .spawn()
        .map_err(|e| Error(format!("cannot run `{}`: {e}", describe(&cmd))))?;
    // Drain stderr on its own thread so neither pipe can fill and stall the child.
    let mut stderr_pipe = child.stderr.take().expect("stderr is piped");
    let stderr_reader = std::thread::spawn(move || {
        let mut buf = Vec::new();
        let _ = stderr_pipe.read_to_end(&mut buf);
        buf
    });
    let mut stdout = Vec::new();
    if let Some(mut pipe) = child.stdout.take() {
        let _ = pipe.read_to_end(&mut stdout);
    }
    let stderr = stderr_reader.join().unwrap_or_default();

    let pid = child.id() as libc::pid_t;
    let mut status: libc::c_int = 0;
    // SAFETY: an all-zero rusage is a valid value of the plain C struct.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let reaped = loop {
        // SAFETY: `status` and `usage` are live, writable locals; `pid` is
        // our own child, which nothing else waits for (`child` is never
        // waited on: dropping a `Child` does not reap it).
        let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
        if r == -1 && std::io::Error::last_os_error().kind() == std::io::ErrorKind::Interrupted {
            continue;
        }
        break r;
    };
    let wall = start.elapsed();
    if reaped != pid {
        return Err(Error(format!(
            "wait4 on `{}` failed: {}",
            describe(&cmd),
            std::io::Error::last_os_error()
        )));
    }
    let run = Run {
        stdout: String::from_utf8_lossy(&stdout).into_owned(),
        stderr: String::from_utf8_lossy(&stderr).into_owned(),
    };
    if !(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0) {
        return Err(Error(format!(
            "`{}` failed (wait status {status:#x})\n--- stdout\n{}--- stderr\n{}",
            describe(&cmd),
            run.stdout,
            run.stderr
        )));
    }
    Ok((
        run,
        Usage {
            wall,
            max_rss_kib: u64::try_from(usage.ru_maxrss).unwrap_or(0),
        },
    ))
}

/// An image a program wrote, with what it printed.
#[derive(Clone, Debug)]
pub struct Rendered {
    pub image: RgbaImage,
    pub stdout: String,
    /// The GL_RENDERER string the program printed, if it printed one
    /// (`renderer: X` from `scene.h`, or osdemo's `GL_RENDERER = X`).
    pub renderer: Option<String>,
}

/// Parses the renderer line a program printed.
pub fn renderer_in(stdout: &str) -> Option<String> {
    stdout.lines().find_map(|line| {
        line.strip_prefix("renderer: ")
            .or_else(|| line.strip_prefix("GL_RENDERER = "))
            .map(|r| r.trim().to_owned())
    })
}

/// Runs `exe image_path` with `env` and reads the PAM/PPM it wrote there.
pub fn render(exe: &Path, image_path: &Path, env: &[(&str, &str)]) -> Result<Rendered> {
    let _ = fs::remove_file(image_path);
    let run = run(exe, &[image_path], env)?;
    let image = images::read_netpbm(image_path)?;
    Ok(Rendered {
        image,
        renderer: renderer_in(&run.stdout),
        stdout: run.stdout,
    })
}

/// The lecture's scene programs: every `c-tests/lecture/*.c`, sorted.
pub fn lecture_programs() -> Result<Vec<PathBuf>> {
    c_files(&repo_root().join("c-tests").join("lecture"))
}

/// The benchmark's scene programs: every `c-tests/bench/*.c`, sorted.
pub fn bench_programs() -> Result<Vec<PathBuf>> {
    c_files(&repo_root().join("c-tests").join("bench"))
}

/// The Programming Guide gallery: every `c-tests/guide/*.c`, sorted.
pub fn guide_programs() -> Result<Vec<PathBuf>> {
    c_files(&repo_root().join("c-tests").join("guide"))
}

fn c_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out: Vec<PathBuf> = fs::read_dir(dir)
        .map_err(|e| Error(format!("{}: {e}", dir.display())))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    out.sort();
    Ok(out)
}
