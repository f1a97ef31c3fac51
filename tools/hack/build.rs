// Feature unification only: see Cargo.toml.
fn main() {}
