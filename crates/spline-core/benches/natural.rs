//! The open natural 2-D spline (knots, slopes by the tridiagonal solve, Hermite coefficients) at
//! n = 10^3 .. 10^6 random-walk points, natively. Prints one JSON line per n on stdout,
//! `{"n":…,"ns_per_point":…,"runs":…}`: the median of `runs` timed solves divided by n, each timing
//! the solve and the freeing of its result, as `npm run bench` times the wasm, d3-shape and
//! TypeScript contenders (the same statistic and the same work, so the ratios compare like with
//! like). `npm run bench` parses these lines, so nothing else goes to stdout.
//!
//! Uniform knots, as d3-shape's `curveNatural` uses (it solves x and y separately against the index).

use std::hint::black_box;
use std::time::Instant;

use spline_core::{solve, DVec2, Method, Options, Parametrization};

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

fn main() {
    let options = Options {
        closed: false,
        parametrization: Parametrization::Uniform,
        method: Method::Natural,
    };
    for n in SIZES {
        let points = random_walk(n);
        let runs = (POINTS_PER_SIZE / n).clamp(MIN_RUNS, MAX_RUNS);
        // One untimed solve first, so that the allocator and caches are warm as in an app.
        black_box(solve(black_box(&points), &options).expect("a random walk solves"));
        let mut seconds: Vec<f64> = (0..runs)
            .map(|_| {
                let start = Instant::now();
                drop(black_box(
                    solve(black_box(&points), &options).expect("a random walk solves"),
                ));
                start.elapsed().as_secs_f64()
            })
            .collect();
        seconds.sort_by(f64::total_cmp);
        let median = seconds[seconds.len() / 2];
        println!(
            "{{\"n\":{n},\"ns_per_point\":{:.3},\"runs\":{runs}}}",
            median * 1e9 / n as f64
        );
    }
}
