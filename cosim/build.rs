//! Compiles the importer's C-variadic FMI 2.0 logger callback (see csrc/fmi2_logger.c).

fn main() {
    println!("cargo:rerun-if-changed=csrc/fmi2_logger.c");
    cc::Build::new()
        .file("csrc/fmi2_logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("fmi2_logger");
}
