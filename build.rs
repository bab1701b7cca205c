//! Build script: generates the C headers and the `OSMesaGetProcAddress` table
//! from the Rust declarations in `src/ffi`, so neither can drift from the code.
//!
//! Outputs, all in `OUT_DIR`:
//! - `gl.h` from `types.rs`, `enums.rs` and every `gl_*.rs`;
//! - `glext.h` from `ext_enums.rs` and every `glext_*.rs` (prototypes under
//!   `GL_GLEXT_PROTOTYPES`, a `PFN…PROC` typedef for each function);
//! - `osmesa.h` from `osmesa.rs`;
//! - `proc_table.rs`: `PROC_TABLE: &[ProcEntry]`, `ProcEntry(name, address)`
//!   for every `#[no_mangle]` `gl*`/`OSMesa*` function of `src/ffi/*.rs`,
//!   sorted by name, referred to as `crate::ffi::NAME`; `src/ffi/osmesa.rs`
//!   `include!`s it and searches it for `OSMesaGetProcAddress`.
//!
//! cbindgen only supplies the C spelling of each item (types, `#define`s,
//! prototypes); the header frame (guards, `GLAPI`/`GLAPIENTRY` macros,
//! `extern "C"`, PFN typedefs) is written here, in the layout of Mesa's
//! headers, so that programs written against those compile unchanged.
//! With `SOFTGL_BLESS_HEADERS=1` the headers are also copied to `include/GL/`,
//! which is what is committed; `tests/headers.rs` fails when the copy is stale.
//!
//! Shapes `src/ffi` items must have for this to work:
//! - entry points: `#[no_mangle] pub extern "C" fn name(...)` (or
//!   `pub unsafe extern "C" fn`), written out in the file, not produced by a
//!   macro (cbindgen and the table scanner read source text, not expansions);
//!   arrays as plain pointers (`*const GLfloat`, not `*const [GLfloat; 16]`);
//! - constants: `pub const NAME: TYPE = LITERAL;` — the literal is copied into
//!   the header as written (`0x0BE2`, `0x00000001`, `0`); every `pub const`
//!   of a header's files becomes a `#define`;
//! - `osmesa.rs`: `pub struct osmesa_context { _private: [u8; 0] }` (not
//!   `#[repr(C)]`, so it stays opaque), `pub type OSMesaContext = *mut
//!   osmesa_context;`, `pub type OSMESAproc = Option<unsafe extern "C" fn()>;`
//!   and `pub const OSMESA_RGBA: GLenum = 0x1908;` etc.; the version macros
//!   `OSMESA_MAJOR_VERSION`/`MINOR`/`PATCH` (11.2.0) are added here unless
//!   `osmesa.rs` defines them.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

/// The GL 1.2/1.3 functions of `gl.h` that get a `PFN…PROC` typedef there, as
/// in Mesa's `gl.h` (which also has them for every `…ARB` function), plus
/// glBlendColor/glBlendEquation, whose typedefs Khronos' `glext.h` provides.
const GL_H_PFN: &[&str] = &[
    "glDrawRangeElements",
    "glTexImage3D",
    "glTexSubImage3D",
    "glCopyTexSubImage3D",
    "glActiveTexture",
    "glSampleCoverage",
    "glCompressedTexImage3D",
    "glCompressedTexImage2D",
    "glCompressedTexImage1D",
    "glCompressedTexSubImage3D",
    "glCompressedTexSubImage2D",
    "glCompressedTexSubImage1D",
    "glGetCompressedTexImage",
    "glBlendColor",
    "glBlendEquation",
];

/// `GLAPI`, `GLAPIENTRY` and the `APIENTRY` family, each only if the includer
/// has not defined it (Win32 uses `__stdcall`, as the system GL does there).
const MACROS: &str = "\
#if defined(_WIN32) && !defined(__CYGWIN__)
#  ifndef GLAPIENTRY
#    define GLAPIENTRY __stdcall
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  ifndef GLAPI
#    define GLAPI extern __attribute__((visibility(\"default\")))
#  endif
#endif
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#ifndef APIENTRY
#define APIENTRY GLAPIENTRY
#endif
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif
#ifndef GLAPIENTRYP
#define GLAPIENTRYP GLAPIENTRY *
#endif
";

const CPP_OPEN: &str = "#ifdef __cplusplus\nextern \"C\" {\n#endif\n";
const CPP_CLOSE: &str = "#ifdef __cplusplus\n}\n#endif\n";

/// Links the stack unwinder (which the panic boundary needs) from the C
/// compiler's static `libgcc_eh.a` instead of the shared `libgcc_s.so.1`,
/// where the target is GNU/Linux and the compiler has the archive: a
/// `libgcc_s.so` linker script naming the archive, in a directory searched
/// before the system's, answers the `-lgcc_s` the standard library asks
/// for. The library then loads one shared object fewer (about 0.3 ms of a
/// process that draws one frame, measured on the benchmark machine), and
/// no `libgcc_s` constructor runs its CPU census. The unwinder stays
/// private (the export list names only GL and OSMesa functions), and no
/// panic leaves the library, so no other module's unwinder ever meets it.
fn static_unwinder(out: &Path) {
    let gnu_linux = std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux")
        && std::env::var("CARGO_CFG_TARGET_ENV").as_deref() == Ok("gnu");
    if !gnu_linux {
        return;
    }
    println!("cargo:rerun-if-env-changed=RUSTC_LINKER");
    let cc = std::env::var("RUSTC_LINKER").unwrap_or_else(|_| "cc".into());
    let Ok(found) = std::process::Command::new(&cc).arg("-print-file-name=libgcc_eh.a").output() else { return };
    let archive = PathBuf::from(String::from_utf8_lossy(&found.stdout).trim());
    // A compiler without the archive prints the bare name back.
    if !found.status.success() || !archive.is_absolute() || !archive.is_file() {
        return;
    }
    let dir = out.join("static-unwinder");
    let script = format!("INPUT(\"{}\")\n", archive.display());
    if fs::create_dir_all(&dir).and_then(|()| fs::write(dir.join("libgcc_s.so"), script)).is_ok() {
        println!("cargo:rustc-link-search=native={}", dir.display());
    }
}

fn main() {
    let root = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR"));
    let ffi = root.join("src/ffi");
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/ffi");
    println!("cargo:rerun-if-env-changed=SOFTGL_BLESS_HEADERS");
    println!("cargo:rustc-env=SOFTGL_GENERATED_HEADERS={}", out.display());
    // The library's references to its own entry points (the
    // `OSMesaGetProcAddress` table: one per function) bind at link time, as
    // relative relocations, instead of one symbol lookup each whenever a
    // process loads it.
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-Bsymbolic-functions");
    }
    static_unwinder(&out);

    let files = ffi_files(&ffi);
    let named = |pred: &dyn Fn(&str) -> bool| -> Vec<PathBuf> {
        files.iter().filter(|p| pred(&stem(p))).cloned().collect()
    };
    let gl_srcs = named(&|s| s == "types" || s == "enums" || s.starts_with("gl_"));
    let ext_srcs = named(&|s| s == "ext_enums" || s.starts_with("glext_"));
    let osmesa_srcs = named(&|s| s == "osmesa");

    let headers = [
        ("gl.h", gl_h(&gl_srcs)),
        ("glext.h", glext_h(&ext_srcs)),
        ("osmesa.h", osmesa_h(&osmesa_srcs)),
    ];
    let bless = std::env::var("SOFTGL_BLESS_HEADERS").is_ok_and(|v| v == "1");
    for (name, text) in &headers {
        let Some(text) = text else { continue };
        write_if_changed(&out.join(name), text);
        if bless {
            write_if_changed(&root.join("include/GL").join(name), text);
        }
    }

    write_if_changed(&out.join("proc_table.rs"), &proc_table(&files));
}

/// `src/ffi/*.rs`, sorted, so every output is independent of directory order.
fn ffi_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    files.retain(|p| p.extension().is_some_and(|e| e == "rs"));
    files.sort();
    files
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap_or_default().to_string_lossy().into_owned()
}

/// Writes only on change, so an unchanged header keeps its mtime.
fn write_if_changed(path: &Path, text: &str) {
    if fs::read_to_string(path).is_ok_and(|old| old == text) {
        return;
    }
    if let Some(dir) = path.parent() {
        fs::create_dir_all(dir).unwrap_or_else(|e| panic!("creating {}: {e}", dir.display()));
    }
    fs::write(path, text).unwrap_or_else(|e| panic!("writing {}: {e}", path.display()));
}

/// The C items cbindgen produced for one header's source files.
#[derive(Default)]
struct Body {
    /// `typedef` lines, in source order.
    typedefs: Vec<String>,
    /// `#define NAME VALUE` pairs, in source order.
    defines: Vec<(String, String)>,
    /// Prototypes, in source order.
    functions: Vec<Function>,
}

/// One prototype, split so it can be printed as a declaration or a PFN type.
struct Function {
    ret: String,
    name: String,
    args: String,
}

impl Function {
    fn prototype(&self) -> String {
        format!("GLAPI {} GLAPIENTRY {}({});\n", self.ret, self.name, self.args)
    }

    fn pfn_typedef(&self) -> String {
        let pfn = format!("PFN{}PROC", self.name.to_ascii_uppercase());
        format!("typedef {} (APIENTRYP {pfn})({});\n", self.ret, self.args)
    }
}

/// Runs cbindgen over `srcs` and splits its C output into [`Body`]. On a
/// cbindgen error (for example a file caught mid-edit) it warns and returns
/// `None`: rustc will report the real problem, and the headers are left as
/// they were.
fn body(srcs: &[PathBuf]) -> Option<Body> {
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        no_includes: true,
        usize_is_size_t: true,
        line_length: usize::MAX,
        style: cbindgen::Style::Tag,
        sort_by: cbindgen::SortKey::None,
        documentation: false,
        ..Default::default()
    };
    config.function.args = cbindgen::Layout::Horizontal;
    config.function.prefix = Some("GLAPI".into());
    let sources: Vec<String> = srcs.iter().filter_map(|p| fs::read_to_string(p).ok()).collect();
    // cbindgen emits only the types its functions use; a header must have all.
    let types: Vec<String> = sources.iter().flat_map(|s| type_names(s)).collect();
    config.export.include = types.clone();

    let mut builder = cbindgen::Builder::new().with_config(config);
    for src in srcs {
        builder = builder.with_src(src);
    }
    let bindings = match builder.generate() {
        Ok(b) => b,
        Err(e) => {
            println!("cargo:warning=header generation skipped: {e}");
            return None;
        }
    };
    let mut c = Vec::new();
    bindings.write(&mut c);
    let c = String::from_utf8(c).expect("cbindgen writes UTF-8");

    let literals: HashMap<String, String> = sources.iter().flat_map(|s| const_literals(s)).collect();
    let mut body = Body::default();
    for line in c.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if let Some(def) = line.strip_prefix("#define ") {
            let (name, value) = def.split_once(' ').unwrap_or((def, ""));
            body.defines.push((name.to_string(), define_value(name, value.trim(), &literals)));
        } else if line.starts_with("typedef ") {
            // cbindgen prints an empty parameter list as `(void)`; Mesa's
            // `OSMESAproc` is `void (*)()`, which also accepts unprototyped
            // function pointers without a cast.
            body.typedefs.push(format!("{}\n", line.replace("(void);", "();")));
        } else if let Some(proto) = line.strip_prefix("GLAPI ") {
            body.functions.push(split_prototype(proto));
        } else if line.starts_with("struct ") && line.ends_with(';') {
            // Forward declaration of an opaque struct; `typedef struct x *X;`
            // declares the tag already.
        } else {
            println!("cargo:warning=build.rs: unexpected cbindgen output line: {line}");
        }
    }
    // Source order rather than cbindgen's order of first use, which would
    // shuffle the header whenever a function starts using a type. The types
    // are plain aliases of C types or pointers, so any order is valid C.
    body.typedefs.sort_by_key(|t| types.iter().position(|n| *n == typedef_name(t)).unwrap_or(usize::MAX));
    for name in sources.iter().flat_map(|s| entry_points(s)) {
        if !body.functions.iter().any(|f| f.name == name) {
            println!("cargo:warning=build.rs: `{name}` is #[no_mangle] but cbindgen did not export it (is it `extern \"C\"`?)");
        }
    }
    Some(body)
}

/// `ret name(args);` → its three parts; `ret` keeps a trailing `*`.
fn split_prototype(proto: &str) -> Function {
    let open = proto.find('(').expect("prototype has a parameter list");
    let head = proto[..open].trim_end();
    let name_start = head.rfind(|c: char| !(c.is_alphanumeric() || c == '_')).map_or(0, |i| i + 1);
    let args = proto[open + 1..].trim_end_matches(';').trim_end();
    let args = args.strip_suffix(')').unwrap_or(args);
    Function {
        ret: head[..name_start].trim_end().to_string(),
        name: head[name_start..].to_string(),
        args: args.split(", ").map(c_parameter).collect::<Vec<_>>().join(", "),
    }
}

/// A parameter with the `_` that a Rust keyword needed as a name dropped
/// again (`GLenum type_` → `GLenum type`), as the C headers spell it.
fn c_parameter(param: &str) -> String {
    const RUST_ONLY_KEYWORDS: &[&str] =
        &["type", "ref", "in", "fn", "mod", "move", "loop", "match", "use", "impl", "where", "self", "trait", "box"];
    match param.strip_suffix('_') {
        Some(p) if RUST_ONLY_KEYWORDS.iter().any(|k| p.ends_with(&format!(" {k}")) || p.ends_with(&format!("*{k}"))) => {
            p.to_string()
        }
        _ => param.to_string(),
    }
}

/// The name a `typedef` line declares: `X` in `typedef T X;` and in
/// `typedef R (*X)(A);`.
fn typedef_name(line: &str) -> &str {
    let decl = match line.find("(*") {
        Some(i) => &line[i + 2..],
        None => line.trim_end().trim_end_matches(';').rsplit([' ', '*']).next().unwrap_or(""),
    };
    let end = decl.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(decl.len());
    &decl[..end]
}

/// Names of `pub type X` and `pub struct X` items in a source file.
fn type_names(src: &str) -> Vec<String> {
    src.lines()
        .filter_map(|l| l.trim().strip_prefix("pub type ").or_else(|| l.trim().strip_prefix("pub struct ")))
        .map(|rest| rest.split(|c: char| !(c.is_alphanumeric() || c == '_')).next().unwrap_or("").to_string())
        .filter(|n| !n.is_empty())
        .collect()
}

/// `NAME → LITERAL` for each `pub const NAME: T = LITERAL;` of a source file.
fn const_literals(src: &str) -> Vec<(String, String)> {
    src.lines()
        .filter_map(|l| {
            let rest = l.trim().strip_prefix("pub const ")?;
            let (name, rest) = rest.split_once(':')?;
            let (_, value) = rest.split_once('=')?;
            Some((name.trim().to_string(), value.trim().trim_end_matches(';').trim().to_string()))
        })
        .collect()
}

/// The value of a `#define`: the Rust literal as written when it denotes the
/// number cbindgen printed (so `0x0BE2` stays `0x0BE2`, not `3042`), else
/// numbers above 9 in Khronos' style (at least four hex digits), else
/// cbindgen's text (an expression or another constant's name).
fn define_value(name: &str, printed: &str, literals: &HashMap<String, String>) -> String {
    let parse = |s: &str| -> Option<u64> {
        let s = s.replace('_', "");
        match s.strip_prefix("0x").or_else(|| s.strip_prefix("0X")) {
            Some(hex) => u64::from_str_radix(hex, 16).ok(),
            None => s.parse().ok(),
        }
    };
    match literals.get(name) {
        Some(lit) if parse(printed).is_some() && parse(lit) == parse(printed) => lit.replace('_', ""),
        _ => match parse(printed) {
            Some(v) if v > 9 => format!("{v:#06X}"),
            _ => printed.to_string(),
        },
    }
}

fn banner(name: &str, what: &str, from: &str) -> String {
    format!(
        "/*\n * {name}: {what}\n *\n * Generated by build.rs from {from}; do not edit.\n \
         * After changing src/ffi, run `SOFTGL_BLESS_HEADERS=1 cargo build`.\n */\n\n"
    )
}

/// Appends `lines` and, if there were any, a blank line after them.
fn push_lines(h: &mut String, lines: impl IntoIterator<Item = String>) {
    let before = h.len();
    h.extend(lines);
    if h.len() > before {
        h.push('\n');
    }
}

fn defines(body: &Body) -> Vec<String> {
    body.defines.iter().map(|(n, v)| format!("#define {n} {v}\n")).collect()
}

fn gl_h(srcs: &[PathBuf]) -> Option<String> {
    let body = body(srcs)?;
    let mut h = banner("gl.h", "OpenGL 1.0-1.3 and GL_ARB_multitexture.", "src/ffi/{types,enums,gl_*}.rs");
    h.push_str("#ifndef __gl_h_\n#define __gl_h_\n\n");
    h.push_str(MACROS);
    h.push_str("\n#include <stddef.h> /* ptrdiff_t */\n\n");
    h.push_str(CPP_OPEN);
    h.push('\n');
    // What Mesa's gl.h announces; programs test these to pick code paths.
    h.push_str("#define GL_VERSION_1_1 1\n#define GL_VERSION_1_2 1\n#define GL_VERSION_1_3 1\n");
    h.push_str("#define GL_ARB_multitexture 1\n\n");
    push_lines(&mut h, body.typedefs.iter().cloned());
    push_lines(&mut h, defines(&body));
    push_lines(&mut h, body.functions.iter().map(Function::prototype));
    push_lines(
        &mut h,
        body.functions
            .iter()
            .filter(|f| f.name.ends_with("ARB") || GL_H_PFN.contains(&f.name.as_str()))
            .map(Function::pfn_typedef),
    );
    h.push_str(CPP_CLOSE);
    h.push_str("\n#ifndef GL_GLEXT_LEGACY\n#include <GL/glext.h>\n#endif\n\n#endif /* __gl_h_ */\n");
    Some(h)
}

fn glext_h(srcs: &[PathBuf]) -> Option<String> {
    let body = body(srcs)?;
    let mut h = banner(
        "glext.h",
        "OpenGL 1.4-1.5 and the ARB/EXT extensions.",
        "src/ffi/{ext_enums,glext_*}.rs",
    );
    // Both guard spellings: Khronos' current one and Mesa's older one.
    h.push_str("#if !defined(__gl_glext_h_) && !defined(__glext_h_)\n");
    h.push_str("#define __gl_glext_h_ 1\n#define __glext_h_ 1\n\n");
    h.push_str("#include <GL/gl.h>\n\n");
    h.push_str(CPP_OPEN);
    h.push('\n');
    push_lines(&mut h, body.typedefs.iter().cloned());
    push_lines(&mut h, defines(&body));
    push_lines(&mut h, body.functions.iter().map(Function::pfn_typedef));
    if !body.functions.is_empty() {
        h.push_str("#ifdef GL_GLEXT_PROTOTYPES\n");
        body.functions.iter().for_each(|f| h.push_str(&f.prototype()));
        h.push_str("#endif /* GL_GLEXT_PROTOTYPES */\n\n");
    }
    h.push_str(CPP_CLOSE);
    h.push_str("\n#endif /* __gl_glext_h_ */\n");
    Some(h)
}

fn osmesa_h(srcs: &[PathBuf]) -> Option<String> {
    let body = body(srcs)?;
    let mut h = banner("osmesa.h", "the OSMesa off-screen rendering API.", "src/ffi/osmesa.rs");
    h.push_str("#ifndef OSMESA_H\n#define OSMESA_H\n\n#include <GL/gl.h>\n\n");
    h.push_str(CPP_OPEN);
    h.push('\n');
    // The OSMesa release whose API this is.
    const VERSION: [(&str, &str); 3] =
        [("OSMESA_MAJOR_VERSION", "11"), ("OSMESA_MINOR_VERSION", "2"), ("OSMESA_PATCH_VERSION", "0")];
    let missing = VERSION.iter().filter(|(name, _)| !body.defines.iter().any(|(n, _)| n == name));
    push_lines(&mut h, missing.map(|(name, value)| format!("#define {name} {value}\n")));
    push_lines(&mut h, defines(&body));
    push_lines(&mut h, body.typedefs.iter().cloned());
    push_lines(&mut h, body.functions.iter().map(Function::prototype));
    h.push_str(CPP_CLOSE);
    h.push_str("\n#endif /* OSMESA_H */\n");
    Some(h)
}

/// Names of the `#[no_mangle]` `extern` functions of one source file: an
/// attribute line, then (after any further attributes or doc comments) the
/// `fn` line.
fn entry_points(src: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut pending = false;
    for line in src.lines().map(str::trim) {
        if line.starts_with("#[no_mangle]") || line.starts_with("#[unsafe(no_mangle)]") {
            pending = true;
        }
        if pending {
            if let Some(i) = line.find("extern \"") {
                let after = &line[i..];
                if let Some(f) = after.find(" fn ") {
                    let name: String =
                        after[f + 4..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                    names.push(name);
                    pending = false;
                }
            } else if !(line.starts_with("#[") || line.starts_with("///") || line.starts_with("//")) {
                pending = false;
            }
        }
    }
    names
}

/// The Rust source of `proc_table.rs`.
fn proc_table(files: &[PathBuf]) -> String {
    let mut names: Vec<String> = files
        .iter()
        .filter_map(|p| fs::read_to_string(p).ok())
        .flat_map(|s| entry_points(&s))
        .filter(|n| n.starts_with("gl") || n.starts_with("OSMesa"))
        .collect();
    names.sort();
    names.dedup();

    let mut t = String::from(
        "// Generated by build.rs from the #[no_mangle] functions of src/ffi; do not edit.\n\n\
         /// One exported entry point: its C name and its address.\n\
         pub struct ProcEntry(pub &'static str, pub *const ());\n\n\
         // SAFETY: the address is of a function, immutable for the whole program;\n\
         // sharing it between threads cannot race.\n\
         unsafe impl Sync for ProcEntry {}\n\n\
         /// Every exported `gl*` and `OSMesa*` function, sorted by name (bytewise)\n\
         /// for binary search.\n\
         pub static PROC_TABLE: &[ProcEntry] = &[\n",
    );
    for n in &names {
        let _ = writeln!(t, "    ProcEntry(\"{n}\", crate::ffi::{n} as *const ()),");
    }
    t.push_str("];\n");
    t
}
