//! Known values of `erfc` and `erf` (`src/special.rs`), on which every Z-test's p-value rests.
//!
//! The tables are mpmath's `erfc`/`erf` at 40 significant digits, rounded to 17 (Python's `math.erfc` agrees to
//! the last digit or two); the sweep compares against an independent double-precision evaluation: the Maclaurin
//! series of `erf` (Abramowitz and Stegun 7.1.5) below 2, the continued fraction of `erfc` (A&S 7.1.14) above.
// The tables keep mpmath's 17 significant digits as printed, more than an f64 holds.
#![allow(clippy::excessive_precision)]

use caustic::special::{erf, erfc};
use std::f64::consts::PI;

/// The relative error that `erfc`'s documentation promises (Numerical Recipes 6.2's `erfcc`: "fractional error
/// everywhere less than 1.2e-7"; the largest found by a fine sweep in mpmath is 1.07e-7, near x = 22.4).
const REL: f64 = 1.2e-7;

/// `(x, erfc x)`, mpmath at 40 digits: both signs, the origin, and the tail down to just above `f64`'s
/// normal range (`erfc 26 = 5.7e-296`).
const ERFC: [(f64, f64); 25] = [
    (-5.0, 1.9999999999984625),
    (-2.0, 1.9953222650189527),
    (-1.0, 1.8427007929497149),
    (-0.5, 1.5204998778130465),
    (-0.1, 1.1124629160182849),
    (-0.001, 1.0011283787909692),
    (0.0, 1.0),
    (0.001, 9.9887162120903076e-1),
    (0.1, 8.875370839817151e-1),
    (0.25, 7.2367360983176307e-1),
    (0.5, 4.7950012218695346e-1),
    (0.75, 2.8884436634648487e-1),
    (1.0, 1.5729920705028513e-1),
    (1.5, 3.3894853524689273e-2),
    (2.0, 4.6777349810472658e-3),
    (2.5, 4.0695201744495894e-4),
    (3.0, 2.2090496998585441e-5),
    (4.0, 1.5417257900280019e-8),
    (5.0, 1.5374597944280349e-12),
    (6.0, 2.1519736712498913e-17),
    (8.0, 1.1224297172982927e-29),
    (10.0, 2.0884875837625448e-45),
    (15.0, 7.2129941724512067e-100),
    (20.0, 5.3958656116079009e-176),
    (26.0, 5.6631924088561428e-296),
];

/// `(x, erf x)`, mpmath at 40 digits: the series branch (`|x| < 0.5`) and the `1 - erfc` branch.
const ERF: [(f64, f64); 9] = [
    (-2.0, -9.9532226501895273e-1),
    (-0.7, -6.7780119383741844e-1),
    (-0.3, -3.2862675945912742e-1),
    (0.01, 1.1283415555849617e-2),
    (0.3, 3.2862675945912742e-1),
    (0.5, 5.2049987781304654e-1),
    (1.0, 8.4270079294971487e-1),
    (2.0, 9.9532226501895273e-1),
    (3.5, 9.9999925690162766e-1),
];

fn rel_err(got: f64, want: f64) -> f64 {
    if want == 0.0 {
        got.abs()
    } else {
        ((got - want) / want).abs()
    }
}

#[test]
fn erfc_matches_known_values() {
    for (x, want) in ERFC {
        let got = erfc(x);
        assert!(rel_err(got, want) < REL, "erfc({x}) = {got:e}, known {want:e} (rel {:.2e})", rel_err(got, want));
    }
}

#[test]
fn erf_matches_known_values() {
    for (x, want) in ERF {
        let got = erf(x);
        assert!(rel_err(got, want) < REL, "erf({x}) = {got:e}, known {want:e} (rel {:.2e})", rel_err(got, want));
    }
}

/// `erfc` by a route that shares nothing with the Chebyshev fit under test: `1 - erf` by the Maclaurin series
/// below 2 (where the cancellation costs at most `e^4 / erfc 2 = 1e4` ulps), and above 2 the
/// continued fraction `erfc x = exp(-x^2) / sqrt(pi) / (x + (1/2) / (x + 1 / (x + (3/2) / (x + ...))))`
/// (A&S 7.1.14) evaluated bottom-up with 2000 terms.
fn erfc_reference(x: f64) -> f64 {
    if x < 0.0 {
        return 2.0 - erfc_reference(-x);
    }
    if x < 2.0 {
        let (x2, mut term, mut sum) = (x * x, x, x);
        for n in 1..200 {
            term *= -x2 / n as f64;
            sum += term / (2 * n + 1) as f64;
            if term.abs() < 1e-18 * sum.abs() {
                break;
            }
        }
        return 1.0 - 2.0 / PI.sqrt() * sum;
    }
    let mut tail = x;
    for k in (1..=2000).rev() {
        tail = x + (k as f64 / 2.0) / tail;
    }
    (-x * x).exp() / PI.sqrt() / tail
}

/// The reference itself against the table, so that a wrong reference cannot excuse a wrong `erfc`.
#[test]
fn the_sweep_reference_matches_the_table() {
    for (x, want) in ERFC {
        assert!(
            rel_err(erfc_reference(x), want) < 1e-11,
            "reference erfc({x}) = {:e}, known {want:e}",
            erfc_reference(x)
        );
    }
}

/// 26,000 points over `[-6, 26]` (steps of about 1.2e-3), every one within the documented error.
#[test]
fn erfc_is_within_its_documented_error_everywhere() {
    let n = 26_000;
    let mut worst = (0.0f64, 0.0f64);
    for i in 0..=n {
        let x = -6.0 + 32.0 * i as f64 / n as f64;
        let e = rel_err(erfc(x), erfc_reference(x));
        if e > worst.0 {
            worst = (e, x);
        }
    }
    println!("worst relative error {:.3e} at x = {}", worst.0, worst.1);
    assert!(worst.0 < REL, "erfc's relative error {:.3e} at x = {}", worst.0, worst.1);
}
