//! Products against a naive reference, serial and split.

use super::*;

fn naive(
    m: usize,
    n: usize,
    k: usize,
    a: impl Fn(usize, usize) -> f32,
    b: impl Fn(usize, usize) -> f32,
) -> Vec<f32> {
    let mut c = vec![0.0; m * n];
    for i in 0..m {
        for j in 0..n {
            c[i * n + j] = (0..k).map(|p| a(i, p) * b(p, j)).sum();
        }
    }
    c
}

fn close(x: &[f32], y: &[f32]) {
    for (a, b) in x.iter().zip(y) {
        assert!((a - b).abs() < 1e-3 * (1.0 + b.abs()), "{a} vs {b}");
    }
}

#[test]
fn one_wide_fast_paths_match_naive() {
    for (m, n, k) in [(37, 1, 45), (1, 29, 33), (31, 17, 1)] {
        check_all(m, n, k);
    }
}

#[test]
fn three_products_match_naive_serial_and_split() {
    check_all(130, 67, 129);
}

fn check_all(m: usize, n: usize, k: usize) {
    let a: Vec<f32> = (0..m * k).map(|i| ((i * 7) % 13) as f32 / 13.0 - 0.5).collect();
    let bt: Vec<f32> = (0..n * k).map(|i| ((i * 5) % 11) as f32 / 11.0 - 0.5).collect();
    let want = naive(m, n, k, |i, p| a[i * k + p], |p, j| bt[j * k + p]);
    let threads = Threads::new(2).expect("pool");
    for split in [false, true] {
        let mut c = vec![0.0; m * n];
        if split {
            threads.install(|| gemm_nt(m, n, k, &a, &bt, 0.0, &mut c))
        } else {
            gemm_nt(m, n, k, &a, &bt, 0.0, &mut c)
        }
        close(&c, &want);
    }
    // nn: B = bt transposed explicitly
    let mut b = vec![0.0; k * n];
    for p in 0..k {
        for j in 0..n {
            b[p * n + j] = bt[j * k + p];
        }
    }
    let mut c = vec![0.0; m * n];
    threads.install(|| gemm_nn(m, n, k, &a, &b, 0.0, &mut c));
    close(&c, &want);
    // tn: A given as [k,m]
    let mut at = vec![0.0; k * m];
    for i in 0..m {
        for p in 0..k {
            at[p * m + i] = a[i * k + p];
        }
    }
    let mut c = vec![1.0; m * n];
    threads.install(|| gemm_tn(m, n, k, &at, &b, 1.0, &mut c));
    let want1: Vec<f32> = want.iter().map(|x| x + 1.0).collect();
    close(&c, &want1);
}
