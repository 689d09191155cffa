//! Builds the C shim behind the FMI 2.0 logger callback (variadic, so it cannot be written in Rust).
fn main() {
    println!("cargo:rerun-if-changed=c/logger_shim.c");
    println!("cargo:rerun-if-changed=c/fmi2_abi.h");
    cc::Build::new()
        .file("c/logger_shim.c")
        .include("c")
        .warnings(true)
        .compile("pamsim_logger_shim");
}
