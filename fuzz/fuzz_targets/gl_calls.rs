//! Fuzz target: arbitrary bytes decoded into a stream of GL calls with arbitrary arguments
//! (`fixedgl::fuzzing::run`, shared with the corpus replay in `tests/fuzz_corpus.rs`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    fixedgl::fuzzing::run(data);
});
