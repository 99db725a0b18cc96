//! Dense control-theory equations on nalgebra: the continuous and discrete algebraic Riccati
//! equations (LQR of a continuous plant, and of the same plant with its action held over a
//! sampling period), and continuous and discrete Lyapunov equations (stationary covariances,
//! quadratic Lyapunov functions). Sizes here are small (n <= 40): the Lyapunov equations are
//! solved exactly through their Kronecker form; the continuous Riccati equation by the matrix
//! sign function of the Hamiltonian, polished by Newton–Kleinman steps; the discrete one by the
//! structure-preserving doubling algorithm, polished by Hewer steps.

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};

/// Largest state dimension the Kronecker-form solvers accept (an n^2 × n^2 LU).
pub const MAX_DIM: usize = 40;

fn check_square(name: &str, m: &DMatrix<f64>, n: usize) -> Result<()> {
    if m.nrows() != n || m.ncols() != n {
        return Err(Error::Numerical(format!(
            "{name} is {}x{}, expected {n}x{n}",
            m.nrows(),
            m.ncols()
        )));
    }
    if n > MAX_DIM {
        return Err(Error::Numerical(format!(
            "dimension {n} exceeds the dense solvers' limit {MAX_DIM}"
        )));
    }
    Ok(())
}

fn solve_vectorized(op: DMatrix<f64>, rhs: &DMatrix<f64>, what: &str) -> Result<DMatrix<f64>> {
    let n = rhs.nrows();
    let b = DVector::from_column_slice(rhs.as_slice());
    let x = op
        .lu()
        .solve(&b)
        .ok_or_else(|| Error::Numerical(format!("{what}: singular (no unique solution)")))?;
    let x = DMatrix::from_column_slice(n, n, x.as_slice());
    Ok((&x + x.transpose()) * 0.5)
}

/// Solves `A X + X A^T + Q = 0` for symmetric `X` (unique when no two eigenvalues of A sum to 0).
/// For Hurwitz A and Q >= 0, X is the stationary covariance of `dx = A x dt + dW`, Cov(dW) = Q dt.
pub fn solve_continuous_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>> {
    let n = a.nrows();
    check_square("A", a, n)?;
    check_square("Q", q, n)?;
    let eye = DMatrix::<f64>::identity(n, n);
    // Column-major vec: vec(A X) = (I ⊗ A) vec X, vec(X A^T) = (A ⊗ I) vec X.
    let op = eye.kronecker(a) + a.kronecker(&eye);
    solve_vectorized(op, &(-q), "continuous Lyapunov equation")
}

/// Solves `X = F X F^T + Q` for symmetric `X` (unique when no two eigenvalues of F multiply to 1).
/// For Schur-stable F, X is the stationary covariance of `x' = F x + w`, Cov(w) = Q.
pub fn solve_discrete_lyapunov(f: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>> {
    let n = f.nrows();
    check_square("F", f, n)?;
    check_square("Q", q, n)?;
    let op = DMatrix::<f64>::identity(n * n, n * n) - f.kronecker(f);
    solve_vectorized(op, q, "discrete Lyapunov equation")
}

/// The eigenvalues of `m` by a Schur decomposition of bounded work; `None` where it does not
/// converge. (nalgebra's `complex_eigenvalues` iterates until the machine epsilon and on some
/// matrices never returns: the computed torque's `[0 I; -900 I -90 I]` is one. At 1e-14 that
/// one converges in microseconds, and no check here needs finer eigenvalues.)
fn eigenvalues(m: &DMatrix<f64>) -> Option<nalgebra::DVector<nalgebra::Complex<f64>>> {
    nalgebra::linalg::Schur::try_new(m.clone(), 1e-14, 1000 * m.nrows().max(1))
        .map(|s| s.complex_eigenvalues())
}

/// The largest real part among the eigenvalues of `m` (NaN where they do not converge, so
/// that a `< 0` check fails).
pub fn spectral_abscissa(m: &DMatrix<f64>) -> f64 {
    eigenvalues(m).map_or(f64::NAN, |l| {
        l.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max)
    })
}

/// The largest eigenvalue modulus of `m` (NaN where the eigenvalues do not converge).
pub fn spectral_radius(m: &DMatrix<f64>) -> f64 {
    eigenvalues(m).map_or(f64::NAN, |l| l.iter().map(|l| l.norm()).fold(0.0, f64::max))
}

/// An LQR design: gain and Riccati solution.
#[derive(Clone, Debug)]
pub struct Lqr {
    /// The gain K of u = -K x.
    pub gain: DMatrix<f64>,
    /// The stabilizing solution P of the Riccati equation; x^T P x is the optimal cost-to-go.
    pub riccati: DMatrix<f64>,
    /// The closed-loop matrix A - B K (of the discrete system, for [`discrete_lqr`]).
    pub closed_loop: DMatrix<f64>,
}

/// Checks the shapes of a Riccati equation's A, B, Q and R; returns R's inverse.
fn riccati_inputs(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>> {
    let (n, m) = (a.nrows(), b.ncols());
    check_square("A", a, n)?;
    check_square("Q", q, n)?;
    if b.nrows() != n || r.nrows() != m || r.ncols() != m {
        return Err(Error::Numerical(format!(
            "B is {}x{}, R is {}x{}: shapes do not match A ({n}x{n})",
            b.nrows(),
            m,
            r.nrows(),
            r.ncols()
        )));
    }
    r.clone()
        .try_inverse()
        .ok_or_else(|| Error::Numerical("R is singular".into()))
}

/// Designs the LQR for `x' = A x + B u` and cost `∫ x^T Q x + u^T R u dt`: solves
/// `A^T P + P A - P B R^-1 B^T P + Q = 0` for the stabilizing P and returns `K = R^-1 B^T P`.
pub fn lqr(a: &DMatrix<f64>, b: &DMatrix<f64>, q: &DMatrix<f64>, r: &DMatrix<f64>) -> Result<Lqr> {
    let n = a.nrows();
    let r_inv = riccati_inputs(a, b, q, r)?;
    let g = b * &r_inv * b.transpose();

    // Hamiltonian H = [[A, -G], [-Q, -A^T]]; its stable invariant subspace gives P.
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(-&g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    let w = matrix_sign(h)?;
    // Roberts: [W12; W22 + I] P = -[W11 + I; W21], solved in the least-squares sense.
    let eye = DMatrix::<f64>::identity(n, n);
    let mut lhs = DMatrix::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n))
        .copy_from(&w.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(w.view((n, n), (n, n)) + &eye));
    let mut rhs = DMatrix::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(w.view((0, 0), (n, n)) + &eye)));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-w.view((n, 0), (n, n))));
    let mut p = lhs
        .svd(true, true)
        .solve(&rhs, 1e-14)
        .map_err(|e| Error::Numerical(format!("Riccati solve: {e}")))?;
    p = (&p + p.transpose()) * 0.5;

    // Newton–Kleinman polish: (A - G P)^T P' + P' (A - G P) + Q + P G P = 0.
    for _ in 0..2 {
        let closed = a - &g * &p;
        let rhs = q + &p * &g * &p;
        p = solve_continuous_lyapunov(&closed.transpose(), &rhs)?;
    }
    let residual = a.transpose() * &p + &p * a - &p * &g * &p + q;
    let scale = q.norm() + (a.transpose() * &p).norm() + (&p * &g * &p).norm();
    let gain = &r_inv * b.transpose() * &p;
    let closed_loop = a - b * &gain;
    let stable = spectral_abscissa(&closed_loop) < 0.0;
    checked("", (residual.norm(), scale), stable, gain, p, closed_loop)
}

/// A solved design, refused when its Riccati residual is not small against the equation's
/// scale or its closed loop is not `stable`; `kind` names the equation.
fn checked(
    kind: &str,
    (residual, scale): (f64, f64),
    stable: bool,
    gain: DMatrix<f64>,
    riccati: DMatrix<f64>,
    closed_loop: DMatrix<f64>,
) -> Result<Lqr> {
    if residual.is_nan() || residual > 1e-9 * scale {
        return Err(Error::Numerical(format!(
            "{kind}Riccati residual {residual:.3e} too large"
        )));
    }
    if !stable {
        return Err(Error::Numerical(format!(
            "no stabilizing {kind}LQR solution ((A, B) not stabilizable?)"
        )));
    }
    Ok(Lqr {
        gain,
        riccati,
        closed_loop,
    })
}

/// The zero-order-hold discretization of `x' = A x + B u` over `dt`: with u held constant for
/// dt, `x(t + dt) = Ad x(t) + Bd u`, where `[[Ad, Bd], [0, I]] = exp([[A, B], [0, 0]] dt)`.
pub fn zero_order_hold(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    dt: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    let (n, m) = (a.nrows(), b.ncols());
    check_square("A", a, n)?;
    if b.nrows() != n {
        return Err(Error::Numerical(format!(
            "B has {} rows, A is {n}x{n}",
            b.nrows()
        )));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(Error::Numerical(format!(
            "the sampling period must be finite and > 0, got {dt}"
        )));
    }
    let mut block = DMatrix::zeros(n + m, n + m);
    block.view_mut((0, 0), (n, n)).copy_from(&(a * dt));
    block.view_mut((0, n), (n, m)).copy_from(&(b * dt));
    let held = block.exp();
    Ok((
        held.view((0, 0), (n, n)).into_owned(),
        held.view((0, n), (n, m)).into_owned(),
    ))
}

/// Designs the LQR for `x_{k+1} = A x_k + B u_k` and cost `Σ x^T Q x + u^T R u`: solves
/// `P = A^T P A - A^T P B (R + B^T P B)^-1 B^T P A + Q` for the stabilizing P and returns
/// `K = (R + B^T P B)^-1 B^T P A`, with `A - B K` Schur-stable.
pub fn discrete_lqr(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<Lqr> {
    let n = a.nrows();
    let r_inv = riccati_inputs(a, b, q, r)?;
    let eye = DMatrix::<f64>::identity(n, n);
    // Doubling (Chu, Fan, Lin 2005): H_k is the cost-to-go of 2^k steps, so it reaches P
    // quadratically where the Riccati recursion takes as many steps as the slowest mode needs.
    let (mut ak, mut gk, mut hk) = (a.clone(), b * &r_inv * b.transpose(), q.clone());
    let mut converged = false;
    for _ in 0..60 {
        let w = (&eye + &gk * &hk).lu().try_inverse().ok_or_else(|| {
            Error::Numerical("discrete Riccati doubling: I + G H singular".into())
        })?;
        let next_h = &hk + ak.transpose() * &hk * &w * &ak;
        let next_g = &gk + &ak * &w * &gk * ak.transpose();
        ak = &ak * &w * &ak;
        let change = (&next_h - &hk).norm();
        hk = (&next_h + next_h.transpose()) * 0.5;
        gk = (&next_g + next_g.transpose()) * 0.5;
        if !hk.iter().all(|v| v.is_finite()) {
            break;
        }
        if change <= 1e-14 * hk.norm() {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(Error::Numerical(
            "no stabilizing discrete LQR solution ((A, B) not stabilizable?)".into(),
        ));
    }
    let gain_of = |p: &DMatrix<f64>| -> Result<DMatrix<f64>> {
        (r + b.transpose() * p * b)
            .lu()
            .solve(&(b.transpose() * p * a))
            .ok_or_else(|| Error::Numerical("R + B^T P B is singular".into()))
    };
    let mut p = hk;
    // Hewer polish: P' = F^T P' F + Q + K^T R K for F = A - B K of the current P.
    for _ in 0..2 {
        let k = gain_of(&p)?;
        let f = a - b * &k;
        p = solve_discrete_lyapunov(&f.transpose(), &(q + k.transpose() * r * &k))?;
    }
    let gain = gain_of(&p)?;
    let residual = a.transpose() * &p * a - a.transpose() * &p * b * &gain + q - &p;
    let scale = q.norm() + (a.transpose() * &p * a).norm();
    let closed_loop = a - b * &gain;
    let stable = spectral_radius(&closed_loop) < 1.0;
    checked(
        "discrete ",
        (residual.norm(), scale),
        stable,
        gain,
        p,
        closed_loop,
    )
}

/// The matrix sign function by the scaled Newton iteration Z <- (Z / c + c Z^-1) / 2.
fn matrix_sign(mut z: DMatrix<f64>) -> Result<DMatrix<f64>> {
    let dim = z.nrows() as f64;
    for _ in 0..100 {
        let lu = z.clone().lu();
        let log_det: f64 = lu.u().diagonal().iter().map(|d| d.abs().ln()).sum();
        let inv = lu.try_inverse().ok_or_else(|| {
            Error::Numerical("Hamiltonian has eigenvalues on the imaginary axis".into())
        })?;
        let c = (log_det / dim).exp();
        let next = (&z / c + inv * c) * 0.5;
        let change = (&next - &z).norm();
        z = next;
        if change <= 1e-13 * z.norm() {
            return Ok(z);
        }
    }
    Err(Error::Numerical(
        "matrix sign iteration did not converge".into(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spectral_figures_return_on_a_matrix_whose_schur_iteration_stalls() {
        // The computed torque's closed loop at omega = 30, zeta = 1.5 on five joints: nalgebra's
        // complex_eigenvalues never returns on it. Each joint's roots of s^2 + 90 s + 900.
        let m = 5;
        let mut a = DMatrix::<f64>::zeros(2 * m, 2 * m);
        for i in 0..m {
            a[(i, m + i)] = 1.0;
            a[(m + i, i)] = -900.0;
            a[(m + i, m + i)] = -90.0;
        }
        let slow = -45.0 + 1125f64.sqrt();
        assert!(
            (spectral_abscissa(&a) - slow).abs() < 1e-9,
            "{}",
            spectral_abscissa(&a)
        );
        assert!((spectral_radius(&a) - (45.0 + 1125f64.sqrt())).abs() < 1e-9);
    }

    #[test]
    fn scalar_riccati_has_the_closed_form() {
        // x' = a x + b u: P = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
        let (a, b, q, r) = (0.7, 2.0, 3.0, 0.5);
        let lqr = lqr(
            &DMatrix::from_element(1, 1, a),
            &DMatrix::from_element(1, 1, b),
            &DMatrix::from_element(1, 1, q),
            &DMatrix::from_element(1, 1, r),
        )
        .unwrap();
        let expected = r * (a + (a * a + b * b * q / r).sqrt()) / (b * b);
        assert!(
            (lqr.riccati[(0, 0)] - expected).abs() < 1e-12,
            "{} vs {expected}",
            lqr.riccati[(0, 0)]
        );
    }

    #[test]
    fn lyapunov_solutions_satisfy_their_equations() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, -0.5, -3.0, 1.0, 0.0, 0.2, -0.7]);
        let q = DMatrix::from_row_slice(3, 3, &[2.0, 0.1, 0.0, 0.1, 1.0, 0.3, 0.0, 0.3, 0.5]);
        let x = solve_continuous_lyapunov(&a, &q).unwrap();
        assert!((&a * &x + &x * a.transpose() + &q).norm() < 1e-12);
        let f = DMatrix::<f64>::identity(3, 3) + &a * 0.1;
        let y = solve_discrete_lyapunov(&f, &q).unwrap();
        assert!((&f * &y * f.transpose() + &q - &y).norm() < 1e-10);
    }

    #[test]
    fn lqr_stabilizes_an_unstable_coupled_system() {
        // A double integrator with an unstable mode, one input: not solvable by a diagonal guess.
        let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.3]);
        let b = DMatrix::from_column_slice(3, 1, &[0.0, 0.0, 1.0]);
        let lqr = lqr(
            &a,
            &b,
            &DMatrix::identity(3, 3),
            &DMatrix::from_element(1, 1, 0.1),
        )
        .unwrap();
        assert!(spectral_abscissa(&lqr.closed_loop) < 0.0);
        let g = &b * 10.0 * b.transpose();
        let residual = a.transpose() * &lqr.riccati + &lqr.riccati * &a
            - &lqr.riccati * g * &lqr.riccati
            + DMatrix::identity(3, 3);
        assert!(residual.norm() < 1e-9, "{}", residual.norm());
        assert!(
            lqr.riccati.clone().cholesky().is_some(),
            "P must be positive definite"
        );
    }

    /// The 3-state unstable test system of `lqr_stabilizes_an_unstable_coupled_system`.
    fn coupled() -> (DMatrix<f64>, DMatrix<f64>) {
        (
            DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.3]),
            DMatrix::from_column_slice(3, 1, &[0.0, 0.0, 1.0]),
        )
    }

    #[test]
    fn zero_order_hold_is_exact_on_closed_forms() {
        // Double integrator: Ad = [[1, dt], [0, 1]], Bd = [dt^2 / 2, dt].
        let dt = 0.3;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_column_slice(2, 1, &[0.0, 1.0]);
        let (ad, bd) = zero_order_hold(&a, &b, dt).unwrap();
        let expected_ad = DMatrix::from_row_slice(2, 2, &[1.0, dt, 0.0, 1.0]);
        assert!((ad - expected_ad).norm() < 1e-14);
        assert!((bd - DMatrix::from_column_slice(2, 1, &[dt * dt / 2.0, dt])).norm() < 1e-14);
        // Scalar x' = a x + b u: Ad = e^{a dt}, Bd = b (e^{a dt} - 1) / a.
        let (a, b) = (-2.5, 0.7);
        let (ad, bd) = zero_order_hold(
            &DMatrix::from_element(1, 1, a),
            &DMatrix::from_element(1, 1, b),
            dt,
        )
        .unwrap();
        assert!((ad[(0, 0)] - (a * dt).exp()).abs() < 1e-14);
        assert!((bd[(0, 0)] - b * ((a * dt).exp() - 1.0) / a).abs() < 1e-14);
        assert!(zero_order_hold(&ad, &bd, 0.0).is_err());
        assert!(zero_order_hold(&ad, &bd, f64::NAN).is_err());
    }

    #[test]
    fn scalar_discrete_riccati_has_the_closed_form() {
        // P = q + a^2 P - a^2 b^2 P^2 / (r + b^2 P), i.e.
        // b^2 P^2 + ((1 - a^2) r - q b^2) P - q r = 0, its positive root. a > 1: unstable.
        let (a, b, q, r) = (1.3, 0.4, 2.0, 0.5);
        let m = |v| DMatrix::from_element(1, 1, v);
        let design = discrete_lqr(&m(a), &m(b), &m(q), &m(r)).unwrap();
        let linear = (1.0 - a * a) * r - q * b * b;
        let expected = (-linear + (linear * linear + 4.0 * b * b * q * r).sqrt()) / (2.0 * b * b);
        let p = design.riccati[(0, 0)];
        assert!((p - expected).abs() < 1e-12 * expected, "{p} vs {expected}");
        assert!((design.gain[(0, 0)] - b * p * a / (r + b * b * p)).abs() < 1e-12);
        assert!(design.closed_loop[(0, 0)].abs() < 1.0);
    }

    #[test]
    fn discrete_lqr_is_optimal_among_gains_and_tends_to_the_continuous_design() {
        let (a, b) = coupled();
        let (q, r) = (DMatrix::identity(3, 3), DMatrix::from_element(1, 1, 0.1));
        let continuous = lqr(&a, &b, &q, &r).unwrap();
        // Cost sum (x'Qx + u'Ru) dt with the action held for dt.
        let sampled = |dt: f64| {
            let (ad, bd) = zero_order_hold(&a, &b, dt).unwrap();
            let design = discrete_lqr(&ad, &bd, &(&q * dt), &(&r * dt)).unwrap();
            (ad, bd, design)
        };
        let (ad, bd, design) = sampled(0.2);
        assert!(spectral_radius(&design.closed_loop) < 1.0);
        assert!(design.riccati.clone().cholesky().is_some(), "P > 0");
        // The continuous gain on the held system costs x'Xx with X = F'XF + (Q + K'RK) dt;
        // the discrete design's x'Px is no more for every x: X - P >= 0 (and != 0 at dt = 0.2).
        let k = &continuous.gain;
        let f = &ad - &bd * k;
        assert!(
            spectral_radius(&f) < 1.0,
            "the continuous gain still stabilizes"
        );
        let x = solve_discrete_lyapunov(&f.transpose(), &((&q + k.transpose() * &r * k) * 0.2))
            .unwrap();
        let gap = (&x - &design.riccati).symmetric_eigenvalues();
        assert!(gap.min() > -1e-10, "{gap}");
        assert!(
            gap.max() > 1e-4,
            "the two designs differ at dt = 0.2: {gap}"
        );
        // Other gains near the optimum cost more too (first-order optimality of K).
        for delta in [-1e-3, 1e-3] {
            let k = &design.gain + DMatrix::from_element(1, 3, delta);
            let f = &ad - &bd * &k;
            let x =
                solve_discrete_lyapunov(&f.transpose(), &((&q + k.transpose() * &r * &k) * 0.2))
                    .unwrap();
            assert!((&x - &design.riccati).symmetric_eigenvalues().min() > -1e-10);
        }
        // As dt -> 0 the held design's gain and cost-to-go tend to the continuous ones, O(dt).
        let (_, _, fine) = sampled(1e-4);
        let gap = (&fine.gain - k).norm() / k.norm();
        assert!(gap < 1e-3, "gain gap {gap}");
        let gap = (&fine.riccati - &continuous.riccati).norm() / continuous.riccati.norm();
        assert!(gap < 1e-3, "P gap {gap}");
    }

    #[test]
    fn discrete_lqr_refuses_an_unstabilizable_pair() {
        // An unstable mode (eigenvalue 1.5) the input cannot reach.
        let a = DMatrix::from_row_slice(2, 2, &[1.5, 0.0, 0.0, 0.5]);
        let b = DMatrix::from_column_slice(2, 1, &[0.0, 1.0]);
        let error = discrete_lqr(
            &a,
            &b,
            &DMatrix::identity(2, 2),
            &DMatrix::from_element(1, 1, 1.0),
        )
        .unwrap_err();
        assert!(error.to_string().contains("stabiliz"), "{error}");
    }
}
