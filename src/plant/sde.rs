//! Integrators for SDEs with additive noise, `dx = f(x) dt + sigma dW`.
//!
//! Euler–Maruyama: `x <- x + h f(x) + sigma dW`, `dW ~ N(0, h I)`. For additive noise it has
//! strong order 1 (Milstein's correction vanishes), which `tests/it/em_convergence.rs` measures.
//! The Brownian increments are passed in, so a test can drive several step sizes with one path.

/// One Euler–Maruyama substep of size `h` in place: `x += h·drift(x) + noise_increment`, where
/// `noise_increment` is `sigma·dW` for this substep (already scaled).
#[inline]
pub fn euler_maruyama_step<const N: usize>(
    x: &mut [f64; N],
    h: f64,
    drift: impl Fn(&[f64; N]) -> [f64; N],
    noise_increment: &[f64; N],
) {
    let f = drift(x);
    for i in 0..N {
        x[i] += h * f[i] + noise_increment[i];
    }
}

/// Whether every component is finite and within `bound` in absolute value.
#[inline]
pub fn within_bound(x: &[f64], bound: f64) -> bool {
    x.iter().all(|v| v.abs() <= bound)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_free_step_on_linear_decay_is_first_order() {
        // x' = -x from 1 over one unit of time: EM gives (1 - h)^(1/h), error ~ h e^-1 / 2.
        let error = |n: usize| {
            let mut x = [1.0];
            let h = 1.0 / n as f64;
            for _ in 0..n {
                euler_maruyama_step(&mut x, h, |x| [-x[0]], &[0.0]);
            }
            (x[0] - (-1.0f64).exp()).abs()
        };
        let ratio = error(100) / error(200);
        assert!(
            (ratio - 2.0).abs() < 0.05,
            "halving h should halve the error, ratio {ratio}"
        );
    }

    #[test]
    fn nan_is_outside_every_bound() {
        assert!(!within_bound(&[0.0, f64::NAN], 1e9));
        assert!(!within_bound(&[f64::INFINITY], 1e9));
        assert!(within_bound(&[-2.0, 2.0], 2.0));
    }
}
