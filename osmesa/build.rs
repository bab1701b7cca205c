//! Sets the SONAME of the drop-in and lays the names programs look for
//! (`libOSMesa.so.8`, the SONAME; `libOSMesa.so`, the link-time name, which is
//! cargo's own output file) beside it in `target/<profile>/`.

use std::path::PathBuf;

fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libOSMesa.so.8");
    // As for libsoftgl.so (see its build script): the entry-point table
    // binds at link time, not by a symbol lookup per entry at load.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-Bsymbolic-functions");
    println!("cargo:rerun-if-changed=build.rs");
    // OUT_DIR is target/<profile>/build/<pkg>-<hash>/out.
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    if let Some(profile_dir) = out.ancestors().nth(3) {
        let link = profile_dir.join("libOSMesa.so.8");
        if std::fs::symlink_metadata(&link).is_err() {
            #[cfg(unix)]
            let _ = std::os::unix::fs::symlink("libOSMesa.so", &link);
        }
    }
}
