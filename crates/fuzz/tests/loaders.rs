//! A few hundred mutants per loader: no panic, no changed weights accepted, and most mutants
//! of a weight file refused (the checksum).

use hexapod_fuzz::{all_loaders, fuzz_loader, Fixtures};

const PER_LOADER: usize = 200;

#[test]
fn every_loader_survives_its_mutants() {
    let fx = Fixtures::new("test").expect("fixtures");
    let loaders = all_loaders(&fx).expect("loaders");
    assert_eq!(loaders.len(), 6);
    for l in &loaders {
        let s = fuzz_loader(l, PER_LOADER, 7).expect("fuzz");
        eprintln!("{s:?}");
        assert_eq!(s.mutants, PER_LOADER);
        assert!(s.passed(), "{s:?}");
        assert_eq!(s.rejected + s.accepted_same + s.accepted_changed + s.panics, PER_LOADER);
        if l.holds_weights {
            assert!(s.rejected > PER_LOADER * 9 / 10, "{s:?}");
        }
    }
}

#[test]
fn the_weight_files_detect_what_they_must() {
    // Regression: before checksums, 9 of 25 corrupted copies of the walk policy loaded.
    let fx = Fixtures::new("detect").expect("fixtures");
    let loaders = all_loaders(&fx).expect("loaders");
    let policy = loaders.iter().find(|l| l.name == "policy").expect("policy loader");
    let path = policy.dir.join("policy.safetensors");
    let mut bytes = std::fs::read(&path).expect("read");
    let n = bytes.len();
    bytes[n - 1000] ^= 0x10;
    std::fs::write(&path, &bytes).expect("write");
    assert!(matches!(policy.verdict(), hexapod_fuzz::Verdict::Rejected(e) if e.contains("checksum")));
}

#[test]
fn same_seed_same_counts() {
    let fx = Fixtures::new("seed").expect("fixtures");
    let loaders = all_loaders(&fx).expect("loaders");
    let cfg = loaders.iter().find(|l| l.name == "config").expect("config loader");
    let a = fuzz_loader(cfg, 40, 3).expect("fuzz");
    let b = fuzz_loader(cfg, 40, 3).expect("fuzz");
    assert_eq!(
        (a.rejected, a.accepted_same, a.accepted_changed),
        (b.rejected, b.accepted_same, b.accepted_changed)
    );
}
