//! The open natural 2-D spline (knots, slopes by the tridiagonal solve, Hermite coefficients; the
//! Bézier points are a reader's) at n = 10^3 .. 10^6 random-walk points, natively, three ways:
//!   floor   a bare 2-D Thomas sweep over the same system, assembled beforehand, recording nothing:
//!           the least any solve of it can do;
//!   curve   `solve_curve`, the curve alone (what the editor asks for while no view shows the system);
//!   full    `solve`, with the system and the Thomas steps kept.
//! Prints one JSON line per n on stdout, `{"n":…,"floor":…,"curve":…,"full":…,"runs":…}` in ns per
//! point: the median of `runs` timed calls divided by n, each timing the call and the freeing of
//! its result, as `npm run bench` times the wasm, d3-shape and TypeScript contenders (the same
//! statistic, so the ratios compare like with like). The three take turns within each run.
//! `npm run bench` parses these lines, so nothing else goes to stdout.
//!
//! Uniform knots, as d3-shape's `curveNatural` uses (it solves x and y separately against the index).

use std::hint::black_box;
use std::time::Instant;

use spline_core::{solve, solve_curve, DVec2, Method, Options, Parametrization};

/// The point counts, 10^3 .. 10^6.
const SIZES: [usize; 4] = [1_000, 10_000, 100_000, 1_000_000];

/// Timed solves per size are as many as fit this budget of points, between MIN_RUNS and MAX_RUNS.
const POINTS_PER_SIZE: usize = 20_000_000;
const MIN_RUNS: usize = 7;
const MAX_RUNS: usize = 1_001;

/// The same walk on every run and machine: a fixed seed of a 64-bit xorshift generator.
const SEED: u64 = 0x5EED_5EED_5EED_5EED;

/// The largest step of the random walk in each coordinate.
const MAX_STEP: f64 = 1.0;

/// A random walk of `count` points, steps uniform in [-MAX_STEP, MAX_STEP] per coordinate.
fn random_walk(count: usize) -> Vec<DVec2> {
    let mut state = SEED;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        // The top 53 bits as a number in [0, 1), then scaled to [-MAX_STEP, MAX_STEP).
        ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * MAX_STEP
    };
    let mut point = DVec2::ZERO;
    (0..count)
        .map(|_| {
            point += DVec2::new(uniform(), uniform());
            point
        })
        .collect()
}

/// The natural system's rows for uniform knots (h = 1): [2, 1 | 3(P_1 - P_0)], then
/// [1, 4, 1 | 3(P_{i+1} - P_{i-1})], then [1, 2 | 3(P_{n-1} - P_{n-2})] (MATH.md), as the floor's input.
fn uniform_natural_system(points: &[DVec2]) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<DVec2>) {
    let n = points.len();
    let mut lower = vec![1.0; n];
    let mut diagonal = vec![4.0; n];
    let mut upper = vec![1.0; n];
    let mut rhs: Vec<DVec2> = (0..n)
        .map(|i| 3.0 * (points[(i + 1).min(n - 1)] - points[i.saturating_sub(1)]))
        .collect();
    (lower[0], diagonal[0], diagonal[n - 1], upper[n - 1]) = (0.0, 2.0, 2.0, 0.0);
    rhs[0] = 3.0 * (points[1] - points[0]);
    rhs[n - 1] = 3.0 * (points[n - 1] - points[n - 2]);
    (lower, diagonal, upper, rhs)
}

/// The floor: x with A x = d by Thomas, x and y together, keeping only c′ and the solution.
fn bare_thomas(lower: &[f64], diagonal: &[f64], upper: &[f64], rhs: &[DVec2]) -> Vec<DVec2> {
    let n = diagonal.len();
    let mut upper_prime = vec![0.0; n];
    let mut solution = vec![DVec2::ZERO; n];
    let (mut c, mut d) = (0.0, DVec2::ZERO);
    for i in 0..n {
        let w = diagonal[i] - lower[i] * c;
        c = upper[i] / w;
        d = (rhs[i] - d * lower[i]) * (1.0 / w);
        upper_prime[i] = c;
        solution[i] = d;
    }
    for i in (0..n - 1).rev() {
        solution[i] = solution[i] - solution[i + 1] * upper_prime[i];
    }
    solution
}

/// The median of each contender's `runs` timings, in seconds, after one untimed call of each; the
/// contenders take turns within each run, so that a change in the machine's load falls on all alike.
fn medians<const N: usize>(runs: usize, contenders: [&dyn Fn(); N]) -> [f64; N] {
    contenders.iter().for_each(|contender| contender());
    let mut seconds = [(); N].map(|()| Vec::with_capacity(runs));
    for _ in 0..runs {
        for (contender, times) in contenders.iter().zip(&mut seconds) {
            let start = Instant::now();
            contender();
            times.push(start.elapsed().as_secs_f64());
        }
    }
    seconds.map(|mut times| {
        times.sort_by(f64::total_cmp);
        times[times.len() / 2]
    })
}

fn main() {
    let options = Options {
        closed: false,
        parametrization: Parametrization::Uniform,
        method: Method::Natural,
    };
    for n in SIZES {
        let points = random_walk(n);
        let runs = (POINTS_PER_SIZE / n).clamp(MIN_RUNS, MAX_RUNS);
        let (lower, diagonal, upper, rhs) = uniform_natural_system(&points);
        let [floor, curve, full] = medians(
            runs,
            [
                &|| {
                    drop(black_box(bare_thomas(
                        black_box(&lower),
                        &diagonal,
                        &upper,
                        &rhs,
                    )))
                },
                &|| {
                    drop(black_box(
                        solve_curve(black_box(&points), &options).expect("a random walk solves"),
                    ))
                },
                &|| {
                    drop(black_box(
                        solve(black_box(&points), &options).expect("a random walk solves"),
                    ))
                },
            ],
        );
        let per_point = |seconds: f64| seconds * 1e9 / n as f64;
        println!(
            "{{\"n\":{n},\"floor\":{:.3},\"curve\":{:.3},\"full\":{:.3},\"runs\":{runs}}}",
            per_point(floor),
            per_point(curve),
            per_point(full)
        );
    }
}
