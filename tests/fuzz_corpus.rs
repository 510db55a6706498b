//! Replays the committed fuzz corpus (`fuzz/corpus/gl_calls/`) through the same decoder the
//! cargo-fuzz target uses, so every input the fuzzer found interesting stays crash-free and
//! writes nothing outside its buffers.

use std::path::PathBuf;

#[test]
fn fuzz_corpus_replays_clean() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/gl_calls");
    let mut inputs: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("fuzz/corpus/gl_calls exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .collect();
    inputs.sort();
    assert!(!inputs.is_empty(), "empty corpus in {}", dir.display());
    for path in &inputs {
        let data = std::fs::read(path).unwrap();
        let result = std::panic::catch_unwind(|| fixedgl::fuzzing::run(&data));
        assert!(result.is_ok(), "corpus input {} failed", path.display());
    }
    println!("replayed {} corpus inputs", inputs.len());
}
