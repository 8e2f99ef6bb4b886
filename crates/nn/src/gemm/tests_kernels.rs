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
