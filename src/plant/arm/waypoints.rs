//! A joint-space reference through a client's time-stamped waypoints: per joint, the cubic spline
//! through them that starts and ends at rest (a clamped spline: position, velocity and
//! acceleration continuous, as computed torque needs q_d''), held at the first waypoint before it
//! and at the last after it.

use crate::error::{Error, Result};

/// The most waypoints one reference may have.
pub const MAX_WAYPOINTS: usize = 10_000;

/// The splines of every joint through the same waypoint times.
#[derive(Clone, Debug, PartialEq)]
pub struct Waypoints {
    times: Vec<f64>,
    /// positions[k][i]: joint i at waypoint k.
    positions: Vec<Vec<f64>>,
    /// The splines' second derivatives at the waypoints, [k][i].
    curvature: Vec<Vec<f64>>,
}

impl Waypoints {
    /// The splines through `rows`, each `[t, q_1, .., q_n]` with t strictly increasing from
    /// t >= 0; a row of another length, a non-finite value or times out of order are refused.
    pub fn new(rows: &[Vec<f64>], n: usize) -> Result<Self> {
        let bad = |why: String| Err(Error::Config(format!("reference_waypoints: {why}")));
        if rows.is_empty() || rows.len() > MAX_WAYPOINTS {
            return bad(format!("needs 1 to {MAX_WAYPOINTS} rows [t, q_1, .., q_n]"));
        }
        for (k, row) in rows.iter().enumerate() {
            if row.len() != n + 1 {
                return bad(format!(
                    "row {k} has {} values; a robot of {n} joints needs {} ([t, q_1, .., q_{n}])",
                    row.len(),
                    n + 1
                ));
            }
            if !row.iter().all(|v| v.is_finite() && v.abs() <= 1e6) {
                return bad(format!(
                    "row {k} holds a non-finite value (or one beyond 1e6)"
                ));
            }
            if k == 0 && row[0] < 0.0 {
                return bad("the first time must be >= 0".into());
            }
            if k > 0 && row[0] <= rows[k - 1][0] {
                return bad(format!("row {k}'s time does not follow row {}'s", k - 1));
            }
        }
        let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let positions: Vec<Vec<f64>> = rows.iter().map(|r| r[1..].to_vec()).collect();
        let per_joint: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let y: Vec<f64> = positions.iter().map(|q| q[i]).collect();
                clamped_curvature(&times, &y)
            })
            .collect();
        let curvature = (0..rows.len())
            .map(|k| per_joint.iter().map(|m| m[k]).collect())
            .collect();
        Ok(Self {
            times,
            positions,
            curvature,
        })
    }

    /// Each joint's position at the waypoints (the first is the default start).
    pub fn positions(&self) -> &[Vec<f64>] {
        &self.positions
    }

    /// q_d(t), q_d'(t), q_d''(t).
    pub fn at(&self, t: f64) -> [Vec<f64>; 3] {
        let n = self.positions[0].len();
        let last = self.times.len() - 1;
        let held = |k: usize| [self.positions[k].clone(), vec![0.0; n], vec![0.0; n]];
        if t <= self.times[0] {
            return held(0);
        }
        if t >= self.times[last] {
            return held(last);
        }
        // The interval [t_k, t_k+1] that holds t.
        let k = self.times.partition_point(|&s| s <= t) - 1;
        let h = self.times[k + 1] - self.times[k];
        let (a, b) = (self.times[k + 1] - t, t - self.times[k]);
        let (m0, m1) = (&self.curvature[k], &self.curvature[k + 1]);
        let (y0, y1) = (&self.positions[k], &self.positions[k + 1]);
        let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for i in 0..n {
            let c0 = y0[i] / h - m0[i] * h / 6.0;
            let c1 = y1[i] / h - m1[i] * h / 6.0;
            out[0][i] =
                m0[i] * a.powi(3) / (6.0 * h) + m1[i] * b.powi(3) / (6.0 * h) + c0 * a + c1 * b;
            out[1][i] = -m0[i] * a * a / (2.0 * h) + m1[i] * b * b / (2.0 * h) - c0 + c1;
            out[2][i] = (m0[i] * a + m1[i] * b) / h;
        }
        out
    }
}

/// The second derivatives at `t` of the cubic spline through (t, y) with zero slope at both
/// ends, by the tridiagonal (Thomas) solve of its continuity conditions.
fn clamped_curvature(t: &[f64], y: &[f64]) -> Vec<f64> {
    let n = t.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    // Row k: sub[k] M_k-1 + diag[k] M_k + sup[k] M_k+1 = rhs[k].
    let (mut sub, mut diag, mut sup, mut rhs) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    diag[0] = 2.0 * h[0];
    sup[0] = h[0];
    rhs[0] = 6.0 * slope[0];
    for k in 1..n - 1 {
        sub[k] = h[k - 1];
        diag[k] = 2.0 * (h[k - 1] + h[k]);
        sup[k] = h[k];
        rhs[k] = 6.0 * (slope[k] - slope[k - 1]);
    }
    sub[n - 1] = h[n - 2];
    diag[n - 1] = 2.0 * h[n - 2];
    rhs[n - 1] = -6.0 * slope[n - 2];
    // Forward elimination, then back substitution (the matrix is diagonally dominant).
    for k in 1..n {
        let w = sub[k] / diag[k - 1];
        diag[k] -= w * sup[k - 1];
        rhs[k] -= w * rhs[k - 1];
    }
    let mut m = vec![0.0; n];
    m[n - 1] = rhs[n - 1] / diag[n - 1];
    for k in (0..n - 1).rev() {
        m[k] = (rhs[k] - sup[k] * m[k + 1]) / diag[k];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn waypoints() -> Waypoints {
        let rows = vec![
            vec![0.0, 0.0, 1.0],
            vec![1.0, 0.5, 0.0],
            vec![2.5, -0.3, 0.2],
            vec![4.0, 0.1, 1.0],
        ];
        Waypoints::new(&rows, 2).unwrap()
    }

    #[test]
    fn the_spline_passes_through_each_waypoint_and_starts_and_ends_at_rest() {
        let w = waypoints();
        for (t, q) in [
            (0.0, [0.0, 1.0]),
            (1.0, [0.5, 0.0]),
            (2.5, [-0.3, 0.2]),
            (4.0, [0.1, 1.0]),
        ] {
            let [p, ..] = w.at(t);
            for i in 0..2 {
                assert!((p[i] - q[i]).abs() < 1e-12, "t = {t}: {p:?}");
            }
        }
        // Clamped: at rest at both ends, approached smoothly (the slope just inside is small).
        for t in [1e-9, 4.0 - 1e-9] {
            let [_, v, _] = w.at(t);
            assert!(v.iter().all(|v| v.abs() < 1e-6), "t = {t}: {v:?}");
        }
        assert_eq!(w.at(-1.0), w.at(0.0));
        assert_eq!(w.at(9.0)[0], vec![0.1, 1.0]);
    }

    #[test]
    fn velocity_and_acceleration_are_the_positions_derivatives_and_continuous() {
        let w = waypoints();
        let d = 1e-6;
        for t in [0.3, 0.999, 1.0, 1.7, 2.5, 3.9] {
            let [p0, v0, a0] = w.at(t - d);
            let [p1, v1, a1] = w.at(t + d);
            let [_, v, a] = w.at(t);
            for i in 0..2 {
                // Central differences: O(d^2) away from the knots, and the spline is C2 at them.
                assert!(((p1[i] - p0[i]) / (2.0 * d) - v[i]).abs() < 1e-6, "t = {t}");
                assert!(((v1[i] - v0[i]) / (2.0 * d) - a[i]).abs() < 1e-5, "t = {t}");
                assert!((a1[i] - a0[i]).abs() < 1e-4, "q'' jumps at t = {t}");
            }
        }
    }

    #[test]
    fn bad_waypoints_are_refused_by_name() {
        let err = |rows: Vec<Vec<f64>>| Waypoints::new(&rows, 2).unwrap_err().to_string();
        assert!(err(vec![]).contains("needs 1 to 10000 rows"));
        assert!(
            err(vec![vec![0.0, 1.0]]).contains("row 0 has 2 values; a robot of 2 joints needs 3")
        );
        assert!(err(vec![vec![0.0, 1.0, f64::NAN]]).contains("row 0 holds a non-finite value"));
        assert!(err(vec![vec![-1.0, 1.0, 0.0]]).contains("the first time must be >= 0"));
        assert!(
            err(vec![vec![1.0, 1.0, 0.0], vec![1.0, 0.0, 0.0]])
                .contains("row 1's time does not follow row 0's")
        );
        // One waypoint: held there.
        let one = Waypoints::new(&[vec![0.0, 0.2, -0.1]], 2).unwrap();
        assert_eq!(one.at(3.0), [vec![0.2, -0.1], vec![0.0; 2], vec![0.0; 2]]);
    }
}
