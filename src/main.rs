//! The `signloom` program: the editor, and the command line for batch work (see docs/cli.md).

fn main() {
    println!("signloom {}", env!("CARGO_PKG_VERSION"));
}
