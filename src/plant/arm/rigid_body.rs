//! The arm's rigid-body model in f64: recursive Newton–Euler inverse dynamics (Featherstone,
//! *Rigid Body Dynamics Algorithms*, §5.3, written with 3-vectors in each link's frame, as
//! Craig's *Introduction to Robotics* §6.5 for revolute and prismatic joints), the
//! joint-space inertia M(q) from it column by column, the bias C(q, q')q' + G(q), forward
//! dynamics q'' = M^-1 (tau - C q' - G - D q'), and the mechanical energy.
//!
//! Shapes: q, q', q'', tau have `dof` components; M is `dof × dof`.

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Rotation3, Unit, Vector3};

use crate::error::{Error, Result};
use crate::plant::arm::description::{ArmDescription, JointKind};

/// The rigid-body model of a serial arm of revolute and prismatic joints under gravity
/// `-gravity · z`.
#[derive(Clone, Debug)]
pub struct RigidBodyModel {
    /// Joint origins (parent -> joint frame at q = 0).
    origins: Vec<Isometry3<f64>>,
    axes: Vec<Unit<Vector3<f64>>>,
    /// Which joints translate along their axis (the others turn about it).
    prismatic: Vec<bool>,
    /// The tip link's pose in the last body's frame.
    tip_offset: Isometry3<f64>,
    masses: Vec<f64>,
    coms: Vec<Vector3<f64>>,
    inertias: Vec<Matrix3<f64>>,
    damping: DVector<f64>,
    armature: DVector<f64>,
    gravity: f64,
}

impl RigidBodyModel {
    /// The model of `arm` with gravity of magnitude `gravity` along -z.
    pub fn new(arm: &ArmDescription, gravity: f64) -> Self {
        Self {
            origins: arm.joints.iter().map(|j| j.origin).collect(),
            axes: arm
                .joints
                .iter()
                .map(|j| Unit::new_normalize(j.axis))
                .collect(),
            prismatic: arm
                .joints
                .iter()
                .map(|j| j.kind == JointKind::Prismatic)
                .collect(),
            tip_offset: arm.tip_offset,
            masses: arm.links.iter().map(|l| l.mass).collect(),
            coms: arm.links.iter().map(|l| l.com).collect(),
            inertias: arm.links.iter().map(|l| l.inertia).collect(),
            damping: DVector::from_iterator(arm.dof(), arm.joints.iter().map(|j| j.damping)),
            armature: DVector::from_iterator(arm.dof(), arm.joints.iter().map(|j| j.armature)),
            gravity,
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.axes.len()
    }

    /// The joints' viscous damping coefficients D (diagonal).
    pub fn damping(&self) -> &DVector<f64> {
        &self.damping
    }

    /// Parent-to-child rotation and the child origin in the parent frame, for joint i at
    /// coordinate q (an angle, or a displacement along the axis).
    fn joint_transform(&self, i: usize, q: f64) -> (Rotation3<f64>, Vector3<f64>) {
        let origin = &self.origins[i];
        if self.prismatic[i] {
            let rotation = origin.rotation.to_rotation_matrix();
            return (
                rotation,
                origin.translation.vector + rotation * (self.axes[i].into_inner() * q),
            );
        }
        let motion = Rotation3::from_axis_angle(&self.axes[i], q);
        (
            origin.rotation.to_rotation_matrix() * motion,
            origin.translation.vector,
        )
    }

    /// Joint i's motion at coordinate q, in its joint frame.
    fn motion(&self, i: usize, q: f64) -> Isometry3<f64> {
        if self.prismatic[i] {
            let d = self.axes[i].into_inner() * q;
            return Isometry3::translation(d.x, d.y, d.z);
        }
        Isometry3::from_parts(
            nalgebra::Translation3::identity(),
            nalgebra::UnitQuaternion::from_axis_angle(&self.axes[i], q),
        )
    }

    /// Inverse dynamics without damping: the torques that give `qdd` at (q, qd), with gravity
    /// scaled by `gravity_scale` (0 for the inertia matrix, 1 for the bias).
    fn rnea(&self, q: &[f64], qd: &[f64], qdd: &[f64], gravity_scale: f64) -> DVector<f64> {
        let n = self.dof();
        let mut rotations = Vec::with_capacity(n);
        let mut offsets = Vec::with_capacity(n);
        let mut forces = Vec::with_capacity(n);
        let mut moments = Vec::with_capacity(n);
        // Base: at rest, accelerating upwards at g stands in for gravity on every link.
        let (mut w, mut wd) = (Vector3::zeros(), Vector3::zeros());
        let mut a = Vector3::new(0.0, 0.0, self.gravity * gravity_scale);
        for i in 0..n {
            let (r, p) = self.joint_transform(i, q[i]);
            let z = self.axes[i].into_inner();
            let rt = r.transpose();
            let a_i = rt * (a + wd.cross(&p) + w.cross(&w.cross(&p)));
            let w_parent = rt * w;
            let (w_i, wd_i, a_i) = if self.prismatic[i] {
                // The slide adds its acceleration and the Coriolis term 2 w x (z d').
                let slide = z * qd[i];
                (
                    w_parent,
                    rt * wd,
                    a_i + w_parent.cross(&slide) * 2.0 + z * qdd[i],
                )
            } else {
                let w_i = w_parent + z * qd[i];
                (
                    w_i,
                    rt * wd + z * qdd[i] + w_parent.cross(&(z * qd[i])),
                    a_i,
                )
            };
            let c = self.coms[i];
            let a_com = a_i + wd_i.cross(&c) + w_i.cross(&w_i.cross(&c));
            forces.push(self.masses[i] * a_com);
            moments.push(self.inertias[i] * wd_i + w_i.cross(&(self.inertias[i] * w_i)));
            rotations.push(r);
            offsets.push(p);
            (w, wd, a) = (w_i, wd_i, a_i);
        }
        let mut tau = DVector::zeros(n);
        let (mut f_next, mut n_next) = (Vector3::zeros(), Vector3::zeros());
        for i in (0..n).rev() {
            // f_next, n_next: the child's force and moment, already in this link's frame.
            let f = forces[i] + f_next;
            let moment = moments[i]
                + n_next
                + self.coms[i].cross(&forces[i])
                + if i + 1 < n {
                    offsets[i + 1].cross(&f_next)
                } else {
                    Vector3::zeros()
                };
            tau[i] = if self.prismatic[i] {
                f.dot(&self.axes[i])
            } else {
                moment.dot(&self.axes[i])
            };
            f_next = rotations[i] * f;
            n_next = rotations[i] * moment;
        }
        tau
    }

    fn check(&self, what: &'static str, v: &[f64]) -> Result<()> {
        crate::error::check_vector(what, v, self.dof())
    }

    /// The joint-space inertia matrix M(q), armature included (symmetric positive definite).
    pub fn mass_matrix(&self, q: &[f64]) -> Result<DMatrix<f64>> {
        self.check("q", q)?;
        let n = self.dof();
        let zeros = vec![0.0; n];
        let mut m = DMatrix::zeros(n, n);
        let mut unit = vec![0.0; n];
        for j in 0..n {
            unit[j] = 1.0;
            m.set_column(j, &self.rnea(q, &zeros, &unit, 0.0));
            unit[j] = 0.0;
        }
        Ok((&m + m.transpose()) * 0.5 + DMatrix::from_diagonal(&self.armature))
    }

    /// The bias torques C(q, q')q' + G(q) (without damping).
    pub fn bias(&self, q: &[f64], qd: &[f64]) -> Result<DVector<f64>> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        Ok(self.rnea(q, qd, &vec![0.0; self.dof()], 1.0))
    }

    /// The gravity torques G(q).
    pub fn gravity_torques(&self, q: &[f64]) -> Result<DVector<f64>> {
        self.bias(q, &vec![0.0; self.dof()])
    }

    /// Inverse dynamics with damping and armature: M q'' + C q' + G + D q'.
    pub fn inverse_dynamics(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<DVector<f64>> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        let damping = self.damping.component_mul(&DVector::from_column_slice(qd));
        let rotors = self
            .armature
            .component_mul(&DVector::from_column_slice(qdd));
        Ok(self.rnea(q, qd, qdd, 1.0) + damping + rotors)
    }

    /// Forward dynamics: q'' = M^-1 (tau - C q' - G - D q').
    pub fn forward_dynamics(&self, q: &[f64], qd: &[f64], tau: &[f64]) -> Result<DVector<f64>> {
        self.check("tau", tau)?;
        let m = self.mass_matrix(q)?;
        let rhs = DVector::from_column_slice(tau)
            - self.bias(q, qd)?
            - self.damping.component_mul(&DVector::from_column_slice(qd));
        m.cholesky()
            .map(|c| c.solve(&rhs))
            .ok_or_else(|| Error::Numerical("M(q) is not positive definite".into()))
    }

    /// World poses of the link frames at q.
    pub fn link_poses(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        let mut pose = Isometry3::identity();
        (0..self.dof())
            .map(|i| {
                pose *= self.origins[i] * self.motion(i, q[i]);
                pose
            })
            .collect()
    }

    /// The tip link's world pose at q (forward kinematics).
    pub fn tip_pose(&self, q: &[f64]) -> Result<Isometry3<f64>> {
        self.check("q", q)?;
        Ok(self.link_poses(q).last().copied().unwrap_or_default() * self.tip_offset)
    }

    /// Kinetic plus gravitational potential energy at (q, q'), J (potential zero at z = 0).
    pub fn energy(&self, q: &[f64], qd: &[f64]) -> Result<f64> {
        let m = self.mass_matrix(q)?;
        let qd = DVector::from_column_slice(qd);
        let kinetic = 0.5 * qd.dot(&(m * &qd));
        let potential: f64 = self
            .link_poses(q)
            .iter()
            .zip(self.masses.iter().zip(&self.coms))
            .map(|(pose, (m, c))| m * self.gravity * (pose * nalgebra::Point3::from(*c)).z)
            .sum();
        Ok(kinetic + potential)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::arm::description::ARM5DOF_URDF;

    fn model() -> RigidBodyModel {
        RigidBodyModel::new(
            &ArmDescription::from_urdf_str(ARM5DOF_URDF, &Default::default()).unwrap(),
            9.81,
        )
    }

    #[test]
    fn energy_rate_equals_power_of_torque_minus_damping() {
        // dE/dt = q'·(tau - D q') for any tau: checks M, C and G together (C's skew property).
        let m = model();
        let q = [0.3, -0.7, 1.1, 0.4, -0.2];
        let qd = [0.5, 1.0, -0.8, 0.3, 0.9];
        let tau = [1.0, -2.0, 0.5, 0.3, -0.1];
        let qdd = m.forward_dynamics(&q, &qd, &tau).unwrap();
        let h = 1e-6;
        let step = |s: f64| -> (Vec<f64>, Vec<f64>) {
            (
                (0..5).map(|i| q[i] + s * h * qd[i]).collect(),
                (0..5).map(|i| qd[i] + s * h * qdd[i]).collect(),
            )
        };
        let (qp, qdp) = step(1.0);
        let (qm, qdm) = step(-1.0);
        let rate = (m.energy(&qp, &qdp).unwrap() - m.energy(&qm, &qdm).unwrap()) / (2.0 * h);
        let power: f64 = (0..5)
            .map(|i| qd[i] * (tau[i] - m.damping()[i] * qd[i]))
            .sum();
        assert!((rate - power).abs() < 1e-6, "dE/dt {rate} vs power {power}");
    }

    #[test]
    fn gravity_is_the_gradient_of_the_potential() {
        let m = model();
        let q = [0.2, 0.9, -0.4, 0.7, 1.3];
        let g = m.gravity_torques(&q).unwrap();
        for j in 0..5 {
            let mut plus = q;
            let mut minus = q;
            plus[j] += 1e-6;
            minus[j] -= 1e-6;
            let grad =
                (m.energy(&plus, &[0.0; 5]).unwrap() - m.energy(&minus, &[0.0; 5]).unwrap()) / 2e-6;
            assert!((grad - g[j]).abs() < 1e-6, "joint {j}: {grad} vs {}", g[j]);
        }
    }
}
