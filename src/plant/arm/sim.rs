//! The arm in rapier3d-f64 as a multibody (reduced coordinates), built from the same
//! [`ArmDescription`] as the rigid-body model.
//!
//! f64 rapier is built from `urdf-rs` directly (`rapier3d-urdf` builds on f32 rapier): the
//! model and the simulation then agree to the integrator's accuracy rather than to f32's.
//! Rapier facts this relies on (DESIGN §3): joint torques are applied as couples (+tau·axis on
//! the child, -tau·axis on the parent) and reset before every substep; the multibody's hidden
//! default damping (0.1) is replaced by the URDF's; gravity is set along -Z (rapier's default is
//! -Y); forward kinematics runs right after insertion; revolute and prismatic joints carry their
//! limits (continuous joints none); a prismatic joint's force is applied as equal and opposite
//! forces at one point of the child and the parent, which moves that joint alone. One
//! rapier step per substep with one solver iteration, so the multibody's mass matrix and
//! Coriolis terms are refreshed every substep. Colliders only with `contacts = "simulate"`
//! (then the geometry's shapes, collision groups and ground); otherwise the links never touch.

use rapier3d_f64::math::{Matrix, Pose, Rotation, Vector};
use rapier3d_f64::prelude::{
    GenericJointBuilder, JointAxesMask, JointAxis, MassProperties, Multibody, MultibodyJointHandle,
    PhysicsWorld, RigidBodyBuilder, RigidBodyHandle,
};

use crate::plant::arm::clearance::{ArmGeometry, pose};
use crate::plant::arm::description::{ArmDescription, JointKind};

fn vector(v: &nalgebra::Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// The rapier world of one arm and the handles into it.
pub struct RapierArm {
    world: PhysicsWorld,
    links: Vec<RigidBodyHandle>,
    axes: Vec<Vector>,
    /// Which joints slide (their coordinate a displacement, their effort a force).
    prismatic: Vec<bool>,
    root_joint: MultibodyJointHandle,
}

impl RapierArm {
    /// Builds the arm at joint positions `q` and velocities `qd`, gravity `gravity` along -Z,
    /// stepping `step_dt` seconds per [`RapierArm::step`]; with `contacts`, its colliders.
    pub fn new(
        arm: &ArmDescription,
        gravity: f64,
        step_dt: f64,
        q: &[f64],
        qd: &[f64],
        contacts: Option<&ArmGeometry>,
    ) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -gravity);
        world.integration_parameters.dt = step_dt;
        world.integration_parameters.num_solver_iterations = 1;
        let base = world.insert_body(RigidBodyBuilder::fixed());
        let mut parent = base;
        let mut frame = nalgebra::Isometry3::identity();
        let mut links = Vec::new();
        let mut root_joint = None;
        for (joint, link) in arm.joints.iter().zip(&arm.links) {
            frame *= joint.origin;
            let inertia =
                Matrix::from_cols_array(&std::array::from_fn(|k| link.inertia[(k % 3, k / 3)]));
            let body = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .pose(pose(&frame))
                    .additional_mass_properties(MassProperties::with_inertia_matrix(
                        vector(&link.com),
                        link.mass,
                        inertia,
                    ))
                    .can_sleep(false),
            );
            // The joint frame's X is the rotation (or sliding) axis, in both bodies' frames.
            let align =
                Pose::from_rotation(Rotation::from_rotation_arc(Vector::X, vector(&joint.axis)));
            let (locked, free) = match joint.kind {
                JointKind::Prismatic => (JointAxesMask::LOCKED_PRISMATIC_AXES, JointAxis::LinX),
                JointKind::Revolute | JointKind::Continuous => {
                    (JointAxesMask::LOCKED_REVOLUTE_AXES, JointAxis::AngX)
                }
            };
            let mut builder = GenericJointBuilder::new(locked)
                .local_frame1(pose(&joint.origin) * align)
                .local_frame2(align)
                .contacts_enabled(false);
            if joint.kind != JointKind::Continuous {
                builder = builder.limits(free, [joint.lower, joint.upper]);
            }
            let data = builder.build();
            let handle = world
                .insert_multibody_joint(parent, body, data)
                .expect("a serial chain is a valid multibody");
            root_joint.get_or_insert(handle);
            links.push(body);
            parent = body;
        }
        for (body, collider) in contacts.map(ArmGeometry::colliders).unwrap_or_default() {
            let parent = body.map(|b| if b == 0 { base } else { links[b - 1] });
            world.insert_collider(collider, parent);
        }
        // Rapier fills a body's mass properties in at its first step; a force applied before it
        // (a prismatic joint's) would take its moment about the body's origin, not its centre of
        // mass. Filled in now, they are the values that step would compute.
        for &handle in &links {
            world.bodies[handle].recompute_mass_properties_from_colliders(&world.colliders);
        }
        let mut sim = Self {
            world,
            links,
            axes: arm.joints.iter().map(|j| vector(&j.axis)).collect(),
            prismatic: arm
                .joints
                .iter()
                .map(|j| j.kind == JointKind::Prismatic)
                .collect(),
            root_joint: root_joint.expect("at least one joint"),
        };
        let per_joint = |f: fn(&crate::plant::arm::description::ArmJoint) -> f64| {
            arm.joints.iter().map(f).collect::<Vec<f64>>()
        };
        let joints = [
            per_joint(|j| j.damping),
            per_joint(|j| j.armature),
            per_joint(|j| j.friction),
        ];
        sim.set_state(q, qd, Some(&joints));
        sim
    }

    fn multibody(&self) -> &Multibody {
        self.world
            .multibody_joints
            .get(self.root_joint)
            .expect("the arm's multibody")
            .0
    }

    /// Sets the joint positions and velocities (and, optionally, each joint's damping, armature
    /// and dry friction).
    fn set_state(&mut self, q: &[f64], qd: &[f64], joints: Option<&[Vec<f64>; 3]>) {
        let (mb, _) = self
            .world
            .multibody_joints
            .get_mut(self.root_joint)
            .expect("the arm's multibody");
        // Until forward kinematics has run, the root (the fixed base) counts as a free joint.
        mb.forward_kinematics(&self.world.bodies, true);
        let current = self.positions();
        let (mb, _) = self
            .world
            .multibody_joints
            .get_mut(self.root_joint)
            .expect("the arm's multibody");
        if let Some([damping, armature, friction]) = joints {
            mb.damping_mut().copy_from_slice(damping);
            mb.armature_mut().copy_from_slice(armature);
            mb.frictions_mut().copy_from_slice(friction);
        }
        let displacement: Vec<f64> = q
            .iter()
            .zip(&current)
            .map(|(target, now)| target - now)
            .collect();
        mb.apply_displacements(&displacement);
        mb.generalized_velocity_mut().copy_from_slice(qd);
        mb.forward_kinematics(&self.world.bodies, true);
        mb.update_rigid_bodies(&mut self.world.bodies, true);
    }

    /// Joint positions, rad (m for a prismatic joint).
    pub fn positions(&self) -> Vec<f64> {
        let mb = self.multibody();
        // Link 0 is the fixed base; a joint's coordinate is its free axis X: angular (index 3)
        // for a revolute joint, linear (index 0) for a prismatic one.
        (1..mb.num_links())
            .map(|i| {
                let coords = mb.link(i).expect("link").joint().coords();
                if self.prismatic[i - 1] {
                    coords[0]
                } else {
                    coords[3]
                }
            })
            .collect()
    }

    /// Joint velocities, rad/s.
    pub fn velocities(&self) -> Vec<f64> {
        self.multibody()
            .generalized_velocity()
            .iter()
            .copied()
            .collect()
    }

    /// Advances one rapier step with joint efforts `tau` (torques, forces on prismatic joints)
    /// held.
    pub fn step(&mut self, tau: &[f64]) {
        for &handle in &self.links {
            self.world.bodies[handle].reset_torques(false);
            self.world.bodies[handle].reset_forces(false);
        }
        for (i, &handle) in self.links.iter().enumerate() {
            if self.prismatic[i] {
                // At the child's frame origin, on the child and (oppositely) on the parent.
                let body = &self.world.bodies[handle];
                let (force, point) = (*body.rotation() * self.axes[i] * tau[i], body.translation());
                self.world.bodies[handle].add_force_at_point(force, point, false);
                if i > 0 {
                    self.world.bodies[self.links[i - 1]].add_force_at_point(-force, point, false);
                }
                continue;
            }
            let couple = *self.world.bodies[handle].rotation() * self.axes[i] * tau[i];
            self.world.bodies[handle].add_torque(couple, false);
            // The first joint's parent is the fixed base, which takes no torque.
            if i > 0 {
                self.world.bodies[self.links[i - 1]].add_torque(-couple, false);
            }
        }
        self.world.step();
    }
}
