//! `fmu-build`: builds and packages the FMUs. See `fmu-build help`.

fn main() {
    std::process::exit(fmu_build::cli::main(std::env::args().skip(1).collect()));
}
