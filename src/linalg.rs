//! Dense control-theory equations on nalgebra: the continuous algebraic Riccati equation (LQR),
//! and continuous and discrete Lyapunov equations (stationary covariances, quadratic Lyapunov
//! functions). Sizes here are small (n <= 40): the Lyapunov equations are solved exactly through
//! their Kronecker form, and the Riccati equation by the matrix sign function of the
//! Hamiltonian, polished by Newton–Kleinman steps.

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

/// The largest real part among the eigenvalues of `m`.
pub fn spectral_abscissa(m: &DMatrix<f64>) -> f64 {
    m.complex_eigenvalues()
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The largest eigenvalue modulus of `m`.
pub fn spectral_radius(m: &DMatrix<f64>) -> f64 {
    m.complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max)
}

/// A continuous-time LQR design: gain and Riccati solution.
#[derive(Clone, Debug)]
pub struct Lqr {
    /// The gain K of u = -K x.
    pub gain: DMatrix<f64>,
    /// The stabilizing solution P of the Riccati equation; x^T P x is the optimal cost-to-go.
    pub riccati: DMatrix<f64>,
    /// The closed-loop matrix A - B K.
    pub closed_loop: DMatrix<f64>,
}

/// Designs the LQR for `x' = A x + B u` and cost `∫ x^T Q x + u^T R u dt`: solves
/// `A^T P + P A - P B R^-1 B^T P + Q = 0` for the stabilizing P and returns `K = R^-1 B^T P`.
pub fn lqr(a: &DMatrix<f64>, b: &DMatrix<f64>, q: &DMatrix<f64>, r: &DMatrix<f64>) -> Result<Lqr> {
    let n = a.nrows();
    let m = b.ncols();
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
    let r_inv = r
        .clone()
        .try_inverse()
        .ok_or_else(|| Error::Numerical("R is singular".into()))?;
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
    if residual.norm() > 1e-9 * scale {
        return Err(Error::Numerical(format!(
            "Riccati residual {:.3e} too large",
            residual.norm()
        )));
    }
    let gain = &r_inv * b.transpose() * &p;
    let closed_loop = a - b * &gain;
    if spectral_abscissa(&closed_loop) >= 0.0 {
        return Err(Error::Numerical(
            "no stabilizing LQR solution ((A, B) not stabilizable?)".into(),
        ));
    }
    Ok(Lqr {
        gain,
        riccati: p,
        closed_loop,
    })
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
}
