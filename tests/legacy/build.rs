//! Builds the transcription of the thesis's C++ and its cxx bridge.
fn main() {
    let files = [
        "cpp/ie/ie.cpp",
        "cpp/CMorphData.cpp",
        "cpp/CWarping.cpp",
        "cpp/bSpline.cpp",
        "cpp/graph.cpp",
        "cpp/bridge.cpp",
    ];
    // Linting links nothing, so under clippy the C++ is not compiled (this
    // script, built by clippy's driver, is a unit of its own: the build's run
    // compiles it).
    let linting = std::env::var_os("RUSTC_WORKSPACE_WRAPPER")
        .and_then(|w| std::path::Path::new(&w).file_stem().map(|s| s.to_string_lossy().contains("clippy")))
        .unwrap_or(false);
    if !linting {
        cxx_build::bridge("src/lib.rs")
            .files(files)
            .include("cpp")
            .include("cpp/ie")
            .std("c++17")
            .flag_if_supported("-w") // the transcription keeps the original's code, warnings and all
            .compile("posewarp_legacy");
    }
    for f in files.iter().chain(&[
        "cpp/ie/ie.h",
        "cpp/common.h",
        "cpp/CMorphData.h",
        "cpp/CWarping.h",
        "cpp/bSpline.h",
        "cpp/graph.h",
        "cpp/bridge.h",
    ]) {
        println!("cargo:rerun-if-changed={f}");
    }
    println!("cargo:rerun-if-changed=src/lib.rs");
}
