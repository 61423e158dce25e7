//! `smclab`: run SMC Lab presets and configurations from the command line.
//!
//! Exit codes: 0 a run completed (or a listing was printed); 2 bad input (a usage error, an
//! invalid configuration, a file that cannot be read or written), before any run; 3 the run
//! diverged; 4 the run stopped at a limit (the ABS lab's `t_max` before the car stopped); 5 a
//! lesson's goal was not met (`smclab lesson`).
//! Output into a closed pipe (`smclab presets | head -1`) ends quietly with 0.

// The CLI is native only; the wasm build of the crate's tests compiles this to nothing.
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(not(target_arch = "wasm32"))]
mod cli;
