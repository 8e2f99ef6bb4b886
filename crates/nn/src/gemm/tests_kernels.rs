//! Every kernel this CPU runs, against a naive product in f64 and against each other.

use super::*;

/// Shapes with full and edge tiles in both directions, `k` across a [`super::packed::KC`]
/// block boundary, and the learner's own (batch 256, widths 12–256).
const SHAPES: [(usize, usize, usize); 9] = [
    (1, 1, 1),
    (5, 7, 3),
    (13, 33, 17),
    (37, 65, 300),
    (256, 36, 256),
    (256, 128, 12),
    (64, 66, 256),
    (150, 520, 40),
    (24, 48, 513),
];

fn operand(len: usize, mul: usize, modulo: usize) -> Vec<f32> {
    (0..len).map(|i| ((i * mul) % modulo) as f32 / modulo as f32 - 0.5).collect()
}

/// `op(A)` and `op(B)` element accessors of a `kind` product on row-major buffers.
fn naive(
    kind: GemmKind,
    (m, n, k): (usize, usize, usize),
    a: &[f32],
    b: &[f32],
    c0: &[f32],
    beta: f32,
) -> Vec<f64> {
    let at = |i: usize, p: usize| f64::from(if kind == GemmKind::Tn { a[p * m + i] } else { a[i * k + p] });
    let bt = |p: usize, j: usize| f64::from(if kind == GemmKind::Nt { b[j * k + p] } else { b[p * n + j] });
    let mut c = vec![0.0; m * n];
    for i in 0..m {
        for j in 0..n {
            let s: f64 = (0..k).map(|p| at(i, p) * bt(p, j)).sum();
            c[i * n + j] = s + f64::from(beta) * f64::from(c0[i * n + j]);
        }
    }
    c
}

fn run(kernel: Kernel, kind: GemmKind, shape: (usize, usize, usize), beta: f32) -> (Vec<f32>, Vec<f64>) {
    let (m, n, k) = shape;
    let a = operand(m * k, 7, 13);
    let b = operand(k * n, 5, 11);
    let c0 = operand(m * n, 3, 7);
    let mut c = c0.clone();
    product_with(kernel, kind, shape, &a, &b, beta, &mut c).expect("kernel runs here");
    (c, naive(kind, shape, &a, &b, &c0, beta))
}

#[test]
fn every_available_kernel_matches_naive_on_every_product() {
    for kernel in Kernel::available() {
        for kind in [GemmKind::Nt, GemmKind::Nn, GemmKind::Tn] {
            for shape in SHAPES {
                for beta in [0.0, 1.0, 0.5] {
                    let (got, want) = run(kernel, kind, shape, beta);
                    for (g, w) in got.iter().zip(&want) {
                        let tol = 1e-5 * (1.0 + shape.2 as f64);
                        assert!(
                            (f64::from(*g) - w).abs() < tol,
                            "{kernel:?} {kind:?} {shape:?} β={beta}: {g} vs {w}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn beta_zero_ignores_nan_in_c() {
    for kernel in Kernel::available() {
        let (m, n, k) = (9, 20, 5);
        let (a, b) = (operand(m * k, 7, 13), operand(k * n, 5, 11));
        let mut c = vec![f32::NAN; m * n];
        product_with(kernel, GemmKind::Nn, (m, n, k), &a, &b, 0.0, &mut c).expect("runs");
        assert!(c.iter().all(|v| v.is_finite()), "{kernel:?} read C with β = 0");
    }
}

#[test]
fn fused_kernels_agree_bit_for_bit() {
    // Avx512, Avx2Fma and PortableFma (= Neon's code) sum in the same order with one rounding
    // per multiply-add, so a policy trained with one is reproduced by another.
    let fused: Vec<Kernel> = Kernel::available()
        .into_iter()
        .filter(|k| matches!(k, Kernel::Avx512 | Kernel::Avx2Fma | Kernel::Neon | Kernel::PortableFma))
        .collect();
    for pair in fused.windows(2) {
        for kind in [GemmKind::Nt, GemmKind::Nn, GemmKind::Tn] {
            for shape in SHAPES {
                let x = run(pair[0], kind, shape, 1.0).0;
                let y = run(pair[1], kind, shape, 1.0).0;
                assert!(x == y, "{:?} and {:?} differ on {kind:?} {shape:?}", pair[0], pair[1]);
            }
        }
    }
}

#[test]
fn split_products_equal_serial_bit_for_bit() {
    // Each element is computed by one block whatever the thread count: same bits.
    let (m, n, k) = (256, 256, 64);
    let (a, b) = (operand(m * k, 7, 13), operand(k * n, 5, 11));
    let (mut c1, mut c2) = (vec![0.0; m * n], vec![0.0; m * n]);
    gemm_nn(m, n, k, &a, &b, 0.0, &mut c1);
    Threads::new(2).expect("pool").install(|| gemm_nn(m, n, k, &a, &b, 0.0, &mut c2));
    assert!(c1 == c2);
}

#[test]
fn kernel_names_round_trip_and_unknown_is_an_error() {
    for k in Kernel::available() {
        assert_eq!(Kernel::from_name(k.name()), Ok(k));
    }
    assert!(matches!(Kernel::from_name("sse9"), Err(KernelError::Unknown(_))));
    assert!(Kernel::detect().runs_here());
}

#[test]
fn the_fastest_kernel_of_the_architecture_is_detected() {
    #[cfg(target_arch = "aarch64")]
    let expected = Kernel::Neon;
    #[cfg(target_arch = "x86_64")]
    let expected = if std::arch::is_x86_feature_detected!("avx512f") {
        Kernel::Avx512
    } else if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        Kernel::Avx2Fma
    } else {
        Kernel::Portable
    };
    #[cfg(not(any(target_arch = "aarch64", target_arch = "x86_64")))]
    let expected = Kernel::Portable;
    assert_eq!(Kernel::detect(), expected);
}

/// Operands with full 24-bit mantissas (a 64-bit LCG), so that a different summation order
/// changes the bits of the result.
fn operand_lcg(len: usize, seed: u64) -> Vec<f32> {
    let mut x = seed;
    (0..len)
        .map(|_| {
            x = x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (x >> 40) as f32 / (1u64 << 24) as f32 - 0.5
        })
        .collect()
}

/// FNV-1a over the bits of a fused kernel's products of every [`SHAPES`] entry and kind.
fn fused_bits_hash(kernel: Kernel) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    for kind in [GemmKind::Nt, GemmKind::Nn, GemmKind::Tn] {
        for (i, shape @ (m, n, k)) in SHAPES.into_iter().enumerate() {
            let (a, b) = (operand_lcg(m * k, 2 * i as u64 + 1), operand_lcg(k * n, 2 * i as u64 + 2));
            let mut c = operand_lcg(m * n, 99);
            product_with(kernel, kind, shape, &a, &b, 1.0, &mut c).expect("kernel runs here");
            for v in c {
                h = (h ^ u64::from(v.to_bits())).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

#[test]
fn fused_products_have_the_same_bits_on_every_architecture() {
    // The value is what the AVX2/FMA kernel gives on x86-64 (AMD EPYC Zen 3); the aarch64 build
    // (NEON, run under qemu-user by scripts/test-aarch64.sh) must give the same bits, so a policy
    // trained on a PC acts bit for bit alike on the robot's ARM computer.
    const X86_AVX2_FMA: u64 = 9_784_128_226_841_803_949;
    let fused = [Kernel::Avx512, Kernel::Avx2Fma, Kernel::Neon, Kernel::PortableFma];
    let available = Kernel::available();
    let here: Vec<Kernel> = fused.into_iter().filter(|k| available.contains(k)).collect();
    if here.is_empty() {
        eprintln!("no fused kernel runs on this CPU: nothing to compare");
        return;
    }
    for k in here {
        assert_eq!(fused_bits_hash(k), X86_AVX2_FMA, "{k:?}");
    }
    // The hash tells roundings apart: the unfused kernel (a rounding after each multiply) differs.
    assert_ne!(fused_bits_hash(Kernel::Portable), X86_AVX2_FMA);
}
