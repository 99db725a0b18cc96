//! The arm's clearance: the smallest signed distance between the URDF's collision primitives of
//! links that are not neighbours in the chain, and between the links and the ground (z = 0),
//! by parry3d's distance and contact queries at the link poses of a joint configuration. What
//! `plant.contacts = "report"` adds to every step's info; the physics never sees it.
//!
//! Left out, and why: neighbouring links (a joint holds their shapes together by design); the
//! base and its child against the ground (the base stands on it; its child turns on the base).

use nalgebra::{Isometry3, Vector3};
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::parry::query;
use rapier3d_f64::parry::shape::{Ball, Capsule, Cuboid, Cylinder, HalfSpace, Shape};

use crate::error::{Error, Result};
use crate::plant::arm::description::{ArmDescription, Collision, Primitive};

/// The name the reports give the ground.
pub const GROUND: &str = "ground";

/// The closest pair of a configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Clearance {
    /// The signed distance, m: the gap between the closest shapes, or minus the deepest
    /// penetration when some overlap (0 when they just touch).
    pub distance: f64,
    /// The two links (or a link and `ground`).
    pub between: [String; 2],
}

/// One shape of one body (0 = the base, i = the child of joint i - 1).
struct BodyShape {
    body: usize,
    origin: Isometry3<f64>,
    shape: Box<dyn Shape>,
}

/// The arm's collision geometry and the pairs it checks.
pub struct ArmGeometry {
    names: Vec<String>,
    shapes: Vec<BodyShape>,
    /// Body pairs checked against each other.
    pairs: Vec<(usize, usize)>,
    /// Bodies checked against the ground.
    grounded: Vec<usize>,
}

fn pose(iso: &Isometry3<f64>) -> Pose {
    let t = iso.translation.vector;
    let q = iso.rotation.quaternion();
    Pose::from_parts(
        Vector::new(t.x, t.y, t.z),
        Rotation::from_xyzw(q.i, q.j, q.k, q.w),
    )
}

/// The parry shape of a URDF primitive, and the turn that maps parry's axis to URDF's z.
fn shape(collision: &Collision, link: &str) -> Result<(Box<dyn Shape>, Isometry3<f64>)> {
    // parry's cylinders lie along y; URDF's along z: a quarter turn about x maps one to the other.
    let y_to_z = Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
    Ok(match &collision.primitive {
        Primitive::Box { size } => (
            Box::new(Cuboid::new(Vector::new(size[0], size[1], size[2]) * 0.5)),
            collision.origin,
        ),
        Primitive::Cylinder { radius, length } => (
            Box::new(Cylinder::new(length / 2.0, *radius)),
            collision.origin * y_to_z,
        ),
        Primitive::Capsule { radius, length } => (
            Box::new(Capsule::new_z(length / 2.0, *radius)),
            collision.origin,
        ),
        Primitive::Sphere { radius } => (Box::new(Ball::new(*radius)), collision.origin),
        Primitive::Mesh { filename } => {
            return Err(Error::Urdf(format!(
                "link '{link}': contacts need collision primitives; mesh '{filename}' is not \
                 supported yet (box, cylinder, capsule, sphere are)"
            )));
        }
    })
}

/// The signed distance between two posed shapes (negative: the penetration depth).
fn signed_distance(p1: &Pose, s1: &dyn Shape, p2: &Pose, s2: &dyn Shape) -> f64 {
    let gap = query::distance(p1, s1, p2, s2).map_or(f64::NAN, |d| d.distance);
    if gap > 0.0 {
        return gap;
    }
    query::contact(p1, s1, p2, s2, 0.0)
        .ok()
        .flatten()
        .map_or(0.0, |c| c.dist.min(0.0))
}

impl ArmGeometry {
    /// The geometry of `arm`'s `<collision>` primitives (a mesh is refused by name).
    pub fn new(arm: &ArmDescription) -> Result<Self> {
        let mut names = vec![arm.base.clone()];
        names.extend(arm.links.iter().map(|l| l.name.clone()));
        let bodies =
            std::iter::once(&arm.base_collisions).chain(arm.links.iter().map(|l| &l.collisions));
        let mut shapes = Vec::new();
        for (body, collisions) in bodies.enumerate() {
            for collision in collisions {
                let (shape, origin) = shape(collision, &names[body])?;
                shapes.push(BodyShape {
                    body,
                    origin,
                    shape,
                });
            }
        }
        let n = names.len();
        let pairs = (0..n)
            .flat_map(|i| (i + 2..n).map(move |j| (i, j)))
            .collect();
        Ok(Self {
            names,
            shapes,
            pairs,
            grounded: (2..n).collect(),
        })
    }

    /// The signed distance of every checked pair at the link poses `links` (the world frames of
    /// the moving links, as `RigidBodyModel::link_poses` gives them; the base at the origin).
    pub fn clearances(&self, links: &[Isometry3<f64>]) -> Vec<Clearance> {
        let frame = |body: usize| {
            if body == 0 {
                Isometry3::identity()
            } else {
                links[body - 1]
            }
        };
        let posed: Vec<(usize, Pose, &dyn Shape)> = self
            .shapes
            .iter()
            .map(|s| (s.body, pose(&(frame(s.body) * s.origin)), s.shape.as_ref()))
            .collect();
        let of = |body: usize| posed.iter().filter(move |(b, _, _)| *b == body);
        let closest = |distances: Vec<f64>| distances.into_iter().reduce(f64::min);
        let mut out = Vec::new();
        for &(i, j) in &self.pairs {
            let distances = of(i)
                .flat_map(|(_, p1, s1)| {
                    of(j).map(move |(_, p2, s2)| signed_distance(p1, *s1, p2, *s2))
                })
                .collect();
            if let Some(distance) = closest(distances) {
                out.push(Clearance {
                    distance,
                    between: [self.names[i].clone(), self.names[j].clone()],
                });
            }
        }
        let ground = HalfSpace::new(Vector::Z);
        let origin = Pose::IDENTITY;
        // The ground first: parry 0.31's contact of a shape with a half-space given second
        // reports the wrong depth (0.20 for a cylinder 0.05 into the ground, measured here).
        for &i in &self.grounded {
            let distances = of(i)
                .map(|(_, p, s)| signed_distance(&origin, &ground, p, *s))
                .collect();
            if let Some(distance) = closest(distances) {
                out.push(Clearance {
                    distance,
                    between: [self.names[i].clone(), GROUND.to_string()],
                });
            }
        }
        out
    }

    /// The closest checked pair at the link poses `links`; `None` for an arm without shapes.
    pub fn clearance(&self, links: &[Isometry3<f64>]) -> Option<Clearance> {
        self.clearances(links)
            .into_iter()
            .min_by(|a, b| a.distance.total_cmp(&b.distance))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::arm::Arm5dofConfig;
    use crate::plant::arm::rigid_body::RigidBodyModel;

    fn at(q: [f64; 5]) -> (ArmGeometry, Vec<Isometry3<f64>>) {
        let arm = Arm5dofConfig::default().description().unwrap();
        let poses = RigidBodyModel::new(&arm, 9.81).link_poses(&q);
        (ArmGeometry::new(&arm).unwrap(), poses)
    }

    fn pair<'a>(all: &'a [Clearance], a: &str, b: &str) -> &'a Clearance {
        all.iter()
            .find(|c| c.between == [a.to_string(), b.to_string()])
            .unwrap_or_else(|| panic!("no pair {a}-{b} in {all:?}"))
    }

    #[test]
    fn the_upright_arm_is_clear_by_its_lengths() {
        // At q = 0 the arm stands straight up. The closest pair is the forearm (top at
        // z = 0.25 + 0.45 + 0.40 = 1.10) and the hand (its box from z = 1.20, past the 0.10 m
        // wrist); the base (top at z = 0.10) and the upper arm (from the shoulder at z = 0.25)
        // are 0.15 m apart; the upper arm's bottom is 0.25 m above the ground.
        let (geometry, poses) = at([0.0; 5]);
        let all = geometry.clearances(&poses);
        // 6 bodies: 4 + 3 + 2 + 1 non-neighbouring pairs, and 4 bodies against the ground.
        assert_eq!(all.len(), 14, "{all:?}");
        let closest = geometry.clearance(&poses).unwrap();
        assert_eq!(closest.between, ["forearm", "hand"]);
        // parry's distances between these primitives are exact: the tolerance is rounding's.
        assert!((closest.distance - 0.10).abs() < 1e-9, "{closest:?}");
        assert!((pair(&all, "base_link", "upper_arm").distance - 0.15).abs() < 1e-9);
        assert!((pair(&all, "upper_arm", GROUND).distance - 0.25).abs() < 1e-9);
    }

    #[test]
    fn a_folded_elbow_drives_the_wrist_into_the_upper_arm() {
        // Elbow at 3 rad (172 degrees): the forearm folds back along the upper arm, and the
        // wrist, 0.40 m from the elbow, ends 0.40 sin(0.14) = 0.056 m from the upper arm's axis,
        // inside its 0.05 m radius plus the wrist's 0.035 m.
        let (geometry, poses) = at([0.0, 0.0, 3.0, 0.0, 0.0]);
        let wrist = pair(&geometry.clearances(&poses), "upper_arm", "wrist").distance;
        assert!(wrist < 0.0, "upper arm to wrist {wrist}");
        // Nothing the report names is clearer than that pair.
        assert!(geometry.clearance(&poses).unwrap().distance <= wrist);
    }

    #[test]
    fn a_forearm_held_above_the_ground_reports_its_height() {
        // The shoulder (z = 0.25) pitched by theta puts the elbow at z = 0.25 + 0.45 cos(theta);
        // with the elbow at -(theta - pi/2) the forearm is level, its underside 0.04 m (its
        // radius) below the elbow. Elbow at z = 0.09: the forearm's underside 0.05 m up.
        let theta = ((0.09f64 - 0.25) / 0.45).acos();
        let q = [0.0, theta, std::f64::consts::FRAC_PI_2 - theta, 0.0, 0.0];
        let (geometry, poses) = at(q);
        let forearm = pair(&geometry.clearances(&poses), "forearm", GROUND).distance;
        // parry's cylinder is exact: the tolerance is floating point's.
        assert!((forearm - 0.05).abs() < 1e-9, "forearm to ground {forearm}");
        // Lower the elbow by 10 cm: the forearm is 5 cm into the ground.
        let theta = ((-0.01f64 - 0.25) / 0.45).acos();
        let q = [0.0, theta, std::f64::consts::FRAC_PI_2 - theta, 0.0, 0.0];
        let (geometry, poses) = at(q);
        let forearm = pair(&geometry.clearances(&poses), "forearm", GROUND).distance;
        assert!((forearm + 0.05).abs() < 1e-9, "forearm to ground {forearm}");
    }
}
