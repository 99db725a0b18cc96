//! The arm's clearance: the smallest signed distance between the URDF's collision primitives of
//! links that are not neighbours in the chain, between the links and the ground (z = 0), and
//! between the moving links and the config's obstacles, by parry3d's distance and contact queries
//! at the link poses of a joint configuration. What `plant.contacts = "report"` adds to every
//! step's info; with `"simulate"` the same pairs are rapier's collision groups.
//!
//! Left out, and why: neighbouring links (a joint holds their shapes together by design); the
//! base and its child against the ground (the base stands on it; its child turns on the base);
//! the base against the obstacles (neither moves); two bodies whose every pair of links with
//! shapes a published SRDF's `disable_collisions` names (MoveIt's "never in contact" and
//! "adjacent" pairs; a shipped robot's own, or `plant.srdf`); without an SRDF, two links whose
//! shapes already touch or overlap at the home pose (the reference's centre), as MoveIt's setup
//! assistant leaves out pairs "in collision by default": a published mesh often overlaps its
//! neighbour's neighbour where they meet, and reporting it at every step would say nothing.

use nalgebra::{Isometry3, Vector3};
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::parry::query;
use rapier3d_f64::parry::shape::{Ball, Capsule, Cuboid, Cylinder, HalfSpace, SharedShape};
use rapier3d_f64::prelude::{
    Collider, ColliderBuilder, Group, InteractionGroups, InteractionTestMode,
};

use crate::error::{Error, Result};
use crate::plant::arm::Obstacle;
use crate::plant::arm::description::{ArmDescription, Collision, Primitive, urdf_pose};
use crate::plant::arm::rigid_body::RigidBodyModel;

/// The name the reports give the ground.
pub const GROUND: &str = "ground";

/// The collision-group bit of the ground; body `i` has bit `i`.
const GROUND_BIT: u32 = 1 << 31;

/// The closest pair of a configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Clearance {
    /// The signed distance, m: the gap between the closest shapes, or minus the deepest
    /// penetration when some overlap (0 when they just touch).
    pub distance: f64,
    /// The two links (or a link and `ground` or an obstacle).
    pub between: [String; 2],
}

/// One shape of one body (0 = the base, i = the child of joint i - 1, then the obstacles).
#[derive(Debug)]
struct BodyShape {
    body: usize,
    /// The shape's pose in its body's frame (an obstacle's: in the world).
    origin: Isometry3<f64>,
    shape: SharedShape,
    /// The radius of a ball about `origin` that holds the shape.
    reach: f64,
}

/// Two posed shapes to compare, and a lower bound on their signed distance.
struct Candidate<'a> {
    pair: usize,
    bound: f64,
    first: (Pose, &'a SharedShape),
    second: Option<(Pose, &'a SharedShape)>,
}

/// The arm's collision geometry, its obstacles, and the pairs it checks.
#[derive(Debug)]
pub struct ArmGeometry {
    /// The base, the moving links, the obstacles.
    names: Vec<String>,
    /// Moving links (bodies `1..=links`).
    links: usize,
    shapes: Vec<BodyShape>,
    /// Body pairs checked against each other.
    pairs: Vec<(usize, usize)>,
    /// Bodies checked against the ground.
    grounded: Vec<usize>,
    /// The ground, z <= 0.
    ground: SharedShape,
}

/// The parry shape of a primitive (a mesh read from its file), and the turn that maps parry's
/// axis to URDF's z.
fn shape(collision: &Collision, owner: &str) -> Result<(SharedShape, Isometry3<f64>)> {
    // parry's cylinders lie along y; URDF's along z: a quarter turn about x maps one to the other.
    let y_to_z = Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
    Ok(match &collision.primitive {
        Primitive::Box { size } => (
            SharedShape::new(Cuboid::new(Vector::new(size[0], size[1], size[2]) * 0.5)),
            collision.origin,
        ),
        Primitive::Cylinder { radius, length } => (
            SharedShape::new(Cylinder::new(length / 2.0, *radius)),
            collision.origin * y_to_z,
        ),
        Primitive::Capsule { radius, length } => (
            SharedShape::new(Capsule::new_z(length / 2.0, *radius)),
            collision.origin,
        ),
        Primitive::Sphere { radius } => (SharedShape::new(Ball::new(*radius)), collision.origin),
        Primitive::Mesh { filename, scale } => {
            (mesh_hull(filename, scale, owner)?, collision.origin)
        }
    })
}

/// The convex hull of a mesh's vertices (STL, Wavefront OBJ or Collada DAE), scaled (as MuJoCo
/// collides meshes: a concave link collides as its hull). A Collada file's `<unit>` and node
/// transforms apply; its `up_axis` must be Z_UP (ROS's convention: such a file is read as it
/// stands), other axes are refused rather than guessed. An OBJ's material library is not read.
fn mesh_hull(filename: &str, scale: &[f64; 3], owner: &str) -> Result<SharedShape> {
    let bad = |why: String| Error::Urdf(format!("link '{owner}': mesh '{filename}': {why}"));
    let extension = std::path::Path::new(filename)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let Some(extension) = extension.filter(|e| ["stl", "obj", "dae"].contains(&e.as_str())) else {
        return Err(bad(
            "only STL, OBJ and Collada (.dae) meshes are read (convert the file, or give the \
             link a primitive)"
                .into(),
        ));
    };
    let bytes = std::fs::read(filename).map_err(|e| bad(format!("cannot read: {e}")))?;
    if extension == "dae" {
        // `<asset>` comes first in a COLLADA document: its up_axis is near the top.
        let head = String::from_utf8_lossy(&bytes[..bytes.len().min(1 << 16)]);
        let axis = head
            .split_once("<up_axis>")
            .and_then(|(_, rest)| rest.split_once('<'))
            .map(|(axis, _)| axis.trim());
        if let Some(axis) = axis.filter(|a| *a != "Z_UP") {
            return Err(bad(format!(
                "its up_axis is {axis}; only Z_UP Collada files are read (export it Z up)"
            )));
        }
    }
    // A stand-in name: the loader picks the format by it and names it in its errors (never the
    // server's path), and the refusing reader keeps an OBJ's `mtllib` from opening files.
    let scene = mesh_loader::Loader::default()
        .load_from_slice_with_reader(&bytes, format!("mesh.{extension}"), |_| {
            Err::<Vec<u8>, _>(std::io::Error::other("not read"))
        })
        .map_err(|e| bad(format!("not a readable {extension} file: {e}")))?;
    let points: Vec<Vector> = scene
        .meshes
        .iter()
        .flat_map(|m| &m.vertices)
        .map(|v| {
            Vector::new(
                f64::from(v[0]) * scale[0],
                f64::from(v[1]) * scale[1],
                f64::from(v[2]) * scale[2],
            )
        })
        .collect();
    if !points.iter().all(|p| p.is_finite()) {
        return Err(bad("a vertex is not finite".into()));
    }
    SharedShape::convex_hull(&points)
        .ok_or_else(|| bad(format!("its {} vertices span no volume", points.len())))
}

/// rapier's pose of an nalgebra isometry.
pub(crate) fn pose(iso: &nalgebra::Isometry3<f64>) -> Pose {
    let t = iso.translation.vector;
    let q = iso.rotation.quaternion();
    Pose::from_parts(
        Vector::new(t.x, t.y, t.z),
        Rotation::from_xyzw(q.i, q.j, q.k, q.w),
    )
}

/// The signed distance between two posed shapes (negative: the penetration depth).
fn signed_distance(p1: &Pose, s1: &SharedShape, p2: &Pose, s2: &SharedShape) -> f64 {
    let (s1, s2) = (s1.as_ref(), s2.as_ref());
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
    /// The geometry of `arm`'s `<collision>` primitives (meshes read from their files) and of
    /// `obstacles` (an obstacle named as a link is refused); without an SRDF, the link pairs that
    /// touch at the joint positions `home` are left out.
    pub fn new(arm: &ArmDescription, obstacles: &[Obstacle], home: &[f64]) -> Result<Self> {
        let mut names = vec![arm.base.clone()];
        names.extend(arm.links.iter().map(|l| l.name.clone()));
        let links = arm.links.len();
        if let Some(o) = obstacles.iter().find(|o| names.contains(&o.name)) {
            return Err(Error::Config(format!(
                "obstacles: '{}' is the name of a link of the arm",
                o.name
            )));
        }
        names.extend(obstacles.iter().map(|o| o.name.clone()));
        if names.len() > 31 {
            return Err(Error::Config(format!(
                "contacts: at most 31 links and obstacles together (rapier's collision groups), \
                 not {}",
                names.len()
            )));
        }
        let placed: Vec<Vec<Collision>> = obstacles
            .iter()
            .map(|o| {
                vec![Collision {
                    origin: urdf_pose(o.xyz, o.rpy),
                    primitive: o.geometry.clone(),
                    link: o.name.clone(),
                }]
            })
            .collect();
        let bodies = std::iter::once(&arm.base_collisions)
            .chain(arm.links.iter().map(|l| &l.collisions))
            .chain(&placed);
        // The links with shapes on each body: a body pair is left out when an SRDF disables
        // every pair of those links between the two bodies.
        let mut shaped: Vec<std::collections::BTreeSet<&str>> =
            vec![Default::default(); names.len()];
        let mut shapes = Vec::new();
        for (body, collisions) in bodies.enumerate() {
            shaped[body].extend(collisions.iter().map(|c| c.link.as_str()));
            for collision in collisions {
                let (shape, origin) = shape(collision, &names[body])?;
                let sphere = shape.compute_local_bounding_sphere();
                shapes.push(BodyShape {
                    body,
                    origin,
                    reach: sphere.center().length() + sphere.radius(),
                    shape,
                });
            }
        }
        let chain = links + 1;
        let disabled = |a: &str, b: &str| {
            arm.disabled_collisions
                .iter()
                .any(|[x, y]| (x == a && y == b) || (x == b && y == a))
        };
        let checked = |&(i, j): &(usize, usize)| {
            let (first, second) = (&shaped[i], &shaped[j]);
            first.is_empty()
                || second.is_empty()
                || !first.iter().all(|a| second.iter().all(|b| disabled(a, b)))
        };
        let mut pairs: Vec<(usize, usize)> = (0..chain)
            .flat_map(|i| (i + 2..chain).map(move |j| (i, j)))
            .filter(checked)
            .collect();
        pairs.extend((1..chain).flat_map(|i| (chain..names.len()).map(move |k| (i, k))));
        let mut geometry = Self {
            names,
            links,
            shapes,
            pairs,
            grounded: (2..chain).collect(),
            ground: SharedShape::new(HalfSpace::new(Vector::Z)),
        };
        if arm.disabled_collisions.is_empty() {
            let poses = RigidBodyModel::new(arm, 0.0).link_poses(home);
            let at_home = geometry.closest_per_pair(&poses);
            let mut distances = at_home.into_iter();
            geometry
                .pairs
                .retain(|&(_, j)| distances.next().is_some_and(|d| d > 0.0) || j >= chain);
        }
        Ok(geometry)
    }

    /// The world frame of `body` given the moving links' frames.
    fn frame(&self, body: usize, links: &[Isometry3<f64>]) -> Isometry3<f64> {
        if (1..=self.links).contains(&body) {
            links[body - 1]
        } else {
            Isometry3::identity()
        }
    }

    /// Every shape pair of every checked body pair, posed, with a lower bound on its signed
    /// distance: the centres' distance less both reaches (translating one shape by the balls'
    /// overlap separates the balls, so no penetration is deeper); for the ground, the height of
    /// the centre less the reach.
    fn candidates(&self, links: &[Isometry3<f64>]) -> Vec<Candidate<'_>> {
        // Each shape posed once: (body, its centre, its pose for parry, the shape).
        let posed: Vec<(usize, Vector3<f64>, Pose, &BodyShape)> = self
            .shapes
            .iter()
            .map(|s| {
                let world = self.frame(s.body, links) * s.origin;
                (s.body, world.translation.vector, pose(&world), s)
            })
            .collect();
        let of = |body: usize| posed.iter().filter(move |(b, ..)| *b == body);
        let mut out = Vec::new();
        for (pair, &(i, j)) in self.pairs.iter().enumerate() {
            for (_, c1, p1, s1) in of(i) {
                for (_, c2, p2, s2) in of(j) {
                    out.push(Candidate {
                        pair,
                        bound: (c1 - c2).norm() - s1.reach - s2.reach,
                        first: (*p1, &s1.shape),
                        second: Some((*p2, &s2.shape)),
                    });
                }
            }
        }
        for (k, &i) in self.grounded.iter().enumerate() {
            for (_, c, p, s) in of(i) {
                out.push(Candidate {
                    pair: self.pairs.len() + k,
                    bound: c.z - s.reach,
                    first: (*p, &s.shape),
                    second: None,
                });
            }
        }
        out
    }

    fn between(&self, pair: usize) -> [String; 2] {
        match self.pairs.get(pair) {
            Some(&(i, j)) => [self.names[i].clone(), self.names[j].clone()],
            None => [
                self.names[self.grounded[pair - self.pairs.len()]].clone(),
                GROUND.to_string(),
            ],
        }
    }

    fn distance(&self, candidate: &Candidate<'_>) -> f64 {
        let (p1, s1) = &candidate.first;
        match &candidate.second {
            Some((p2, s2)) => signed_distance(p1, s1, p2, s2),
            // The ground first: parry 0.31's contact of a shape with a half-space given
            // second reports the wrong depth (0.20 for a cylinder 0.05 into the ground).
            None => signed_distance(&Pose::IDENTITY, &self.ground, p1, s1),
        }
    }

    /// The signed distance of each checked pair (in [`ArmGeometry::pairs`]' order, then the
    /// grounded bodies'), infinite for a pair without shapes.
    fn closest_per_pair(&self, links: &[Isometry3<f64>]) -> Vec<f64> {
        let mut closest = vec![f64::INFINITY; self.pairs.len() + self.grounded.len()];
        for candidate in self.candidates(links) {
            let d = self.distance(&candidate);
            closest[candidate.pair] = closest[candidate.pair].min(d);
        }
        closest
    }

    /// The signed distance of every checked pair at the link poses `links` (the world frames of
    /// the moving links, as `RigidBodyModel::link_poses` gives them; the base at the origin).
    pub fn clearances(&self, links: &[Isometry3<f64>]) -> Vec<Clearance> {
        self.closest_per_pair(links)
            .into_iter()
            .enumerate()
            .filter(|(_, d)| d.is_finite())
            .map(|(pair, distance)| Clearance {
                distance,
                between: self.between(pair),
            })
            .collect()
    }

    /// The closest checked pair at the link poses `links`; `None` for an arm without shapes.
    /// It queries the pairs in the order of their lower bounds and stops at the first bound
    /// beyond the closest distance found: the same answer as the minimum of
    /// [`ArmGeometry::clearances`], for a few queries.
    pub fn clearance(&self, links: &[Isometry3<f64>]) -> Option<Clearance> {
        let mut candidates = self.candidates(links);
        candidates.sort_by(|a, b| a.bound.total_cmp(&b.bound));
        let mut best: Option<(f64, usize)> = None;
        for candidate in &candidates {
            if best.is_some_and(|(d, _)| candidate.bound > d) {
                break;
            }
            let d = self.distance(candidate);
            if best.is_none_or(|(closest, _)| d < closest) {
                best = Some((d, candidate.pair));
            }
        }
        best.map(|(distance, pair)| Clearance {
            distance,
            between: self.between(pair),
        })
    }

    /// The collision groups of `body`: its own bit, and the bits of the bodies (and the ground)
    /// it is checked against, so rapier resolves contacts between exactly the reported pairs.
    fn groups(&self, body: usize) -> InteractionGroups {
        let mut filter = 0u32;
        for &(i, j) in &self.pairs {
            if i == body {
                filter |= 1 << j;
            }
            if j == body {
                filter |= 1 << i;
            }
        }
        if self.grounded.contains(&body) {
            filter |= GROUND_BIT;
        }
        InteractionGroups::new(
            Group::from_bits_retain(1 << body),
            Group::from_bits_retain(filter),
            InteractionTestMode::And,
        )
    }

    /// Rapier colliders of every shape and of the ground, each with the index of the arm's body
    /// it belongs to (0 the base, i the child of joint i - 1) or `None` when fixed in the world
    /// (the obstacles, the ground). They add no mass (the URDF's inertials are the bodies').
    pub fn colliders(&self) -> Vec<(Option<usize>, Collider)> {
        let mut out: Vec<(Option<usize>, Collider)> = self
            .shapes
            .iter()
            .map(|s| {
                let collider = ColliderBuilder::new(s.shape.clone())
                    .position(pose(&s.origin))
                    .density(0.0)
                    .collision_groups(self.groups(s.body))
                    .build();
                ((s.body <= self.links).then_some(s.body), collider)
            })
            .collect();
        let grounded = self.grounded.iter().fold(0u32, |bits, b| bits | 1 << b);
        let ground = ColliderBuilder::new(self.ground.clone())
            .collision_groups(InteractionGroups::new(
                Group::from_bits_retain(GROUND_BIT),
                Group::from_bits_retain(grounded),
                InteractionTestMode::And,
            ))
            .build();
        out.push((None, ground));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::arm::description::ARM5DOF_URDF;
    use crate::plant::arm::rigid_body::RigidBodyModel;
    use crate::plant::arm::{ArmConfig, Obstacle};

    fn at(q: [f64; 5]) -> (ArmGeometry, Vec<Isometry3<f64>>) {
        let arm = ArmConfig::default().description().unwrap();
        let poses = RigidBodyModel::new(&arm, 9.81).link_poses(&q);
        (ArmGeometry::new(&arm, &[], &[0.0; 5]).unwrap(), poses)
    }

    fn pair<'a>(all: &'a [Clearance], a: &str, b: &str) -> &'a Clearance {
        all.iter()
            .find(|c| c.between == [a.to_string(), b.to_string()])
            .unwrap_or_else(|| panic!("no pair {a}-{b} in {all:?}"))
    }

    /// The checked link-link pairs of a shipped robot at its home pose, with and without its
    /// SRDF's disabled pairs.
    fn checked_pairs(robot: &str) -> [std::collections::BTreeSet<[String; 2]>; 2] {
        let config = ArmConfig {
            robot: Some(robot.into()),
            ..ArmConfig::generic()
        };
        let arm = config.description().unwrap();
        let q = config.resolve(&arm).unwrap().initial_position;
        let poses = RigidBodyModel::new(&arm, 9.81).link_poses(&q);
        let mut bare = arm.clone();
        bare.disabled_collisions.clear();
        [&arm, &bare].map(|arm| {
            let geometry = ArmGeometry::new(arm, &[], &q).unwrap();
            geometry
                .clearances(&poses)
                .into_iter()
                .map(|c| c.between)
                .filter(|[_, b]| b != GROUND)
                .collect()
        })
    }

    #[test]
    fn a_shipped_srdf_leaves_out_the_pairs_it_disables_and_only_those() {
        let pair = |a: &str, b: &str| [a.to_string(), b.to_string()];
        // UR5: 7 bodies, 15 non-adjacent pairs. Its SRDF disables base-upper arm and
        // forearm-wrist 2 (the base body is `world` with base_link welded); it disables forearm-
        // wrist 3 and wrist 1-wrist 3 too, but the wrist 3 body also holds ee_link's 1 cm box,
        // which the SRDF does not name: those two stay checked.
        let [with, without] = checked_pairs("ur5");
        assert_eq!(without.len(), 15, "{without:?}");
        let left_out: Vec<_> = without.difference(&with).cloned().collect();
        assert_eq!(
            left_out,
            [
                pair("forearm_link", "wrist_2_link"),
                pair("world", "upper_arm_link"),
            ]
        );
        // Panda: link 3 and the hand body (link 7, the hand, both fingers) are disabled pairwise,
        // so left out; link 5 and the hand body stay, as the SRDF leaves link 5 and the fingers.
        let [with, without] = checked_pairs("panda");
        assert!(without.contains(&pair("panda_link3", "panda_link7")));
        assert!(!with.contains(&pair("panda_link3", "panda_link7")));
        assert!(!with.contains(&pair("panda_link0", "panda_link2")));
        assert!(with.contains(&pair("panda_link5", "panda_link7")));
        assert!(with.is_subset(&without));
    }

    #[test]
    fn an_srdf_naming_a_link_the_arm_lacks_is_refused() {
        let mut arm = ArmConfig::default().description().unwrap();
        let err = arm
            .disable_collisions_from_srdf(
                r#"<robot name="a"><disable_collisions link1="turret" link2="elbow"/></robot>"#,
            )
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("names 'elbow', which is not a link of the arm"),
            "{err}"
        );
        arm.disable_collisions_from_srdf(
            r#"<robot name="a"><group name="g"/><disable_collisions link1="turret" link2="forearm" reason="Never"/></robot>"#,
        )
        .unwrap();
        assert_eq!(
            arm.disabled_collisions,
            [["turret".to_string(), "forearm".to_string()]]
        );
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
    fn an_obstacle_is_reported_against_the_moving_links_by_name() {
        // A 0.1 m ball 0.2 m beside the upright upper arm's axis (radius 0.05, z 0.25 to 0.70):
        // 0.05 m of clearance, closer than the forearm and the hand (0.10).
        let arm = ArmConfig::default().description().unwrap();
        let ball = Obstacle {
            name: "ball".into(),
            xyz: [0.2, 0.0, 0.5],
            rpy: [0.0; 3],
            geometry: Primitive::Sphere { radius: 0.1 },
        };
        let geometry = ArmGeometry::new(&arm, std::slice::from_ref(&ball), &[0.0; 5]).unwrap();
        let poses = RigidBodyModel::new(&arm, 9.81).link_poses(&[0.0; 5]);
        let all = geometry.clearances(&poses);
        // 14 pairs as without it, and the ball against each of the 5 moving links (not the base).
        assert_eq!(all.len(), 19, "{all:?}");
        let closest = geometry.clearance(&poses).unwrap();
        assert_eq!(closest.between, ["upper_arm", "ball"]);
        assert!((closest.distance - 0.05).abs() < 1e-9, "{closest:?}");
        // Named as a link, it is refused.
        let clash = Obstacle {
            name: "hand".into(),
            ..ball
        };
        let err = ArmGeometry::new(&arm, &[clash], &[0.0; 5])
            .err()
            .unwrap()
            .to_string();
        assert!(err.contains("'hand' is the name of a link"), "{err}");
    }

    #[test]
    fn the_bounded_search_finds_the_minimum_of_every_pair() {
        // Over configurations across the joint ranges, with a box and a ball in the workspace:
        // the pruned search (what every step pays for) names the same distance as the minimum
        // of all pairs, bit for bit.
        let arm = ArmConfig::default().description().unwrap();
        let obstacles = [
            Obstacle {
                name: "table".into(),
                xyz: [0.6, 0.0, 0.2],
                rpy: [0.0, 0.0, 0.3],
                geometry: Primitive::Box {
                    size: [0.4, 0.8, 0.4],
                },
            },
            Obstacle {
                name: "ball".into(),
                xyz: [-0.3, 0.4, 0.8],
                rpy: [0.0; 3],
                geometry: Primitive::Sphere { radius: 0.15 },
            },
        ];
        let geometry = ArmGeometry::new(&arm, &obstacles, &[0.0; 5]).unwrap();
        let model = RigidBodyModel::new(&arm, 9.81);
        let mut pairs = std::collections::BTreeSet::new();
        for k in 0..400 {
            let q: [f64; 5] = std::array::from_fn(|i| 2.9 * ((k * (i + 3)) as f64 * 0.37).sin());
            let poses = model.link_poses(&q);
            let all = geometry.clearances(&poses);
            let minimum = all.iter().map(|c| c.distance).fold(f64::INFINITY, f64::min);
            let closest = geometry.clearance(&poses).unwrap();
            assert_eq!(closest.distance.to_bits(), minimum.to_bits(), "q = {q:?}");
            pairs.insert(closest.between.clone());
        }
        // The configurations exercise more than one closest pair, the ground and an obstacle.
        assert!(pairs.len() >= 4, "{pairs:?}");
        assert!(pairs.iter().any(|p| p[1] == GROUND), "{pairs:?}");
        assert!(
            pairs.iter().any(|p| p[1] == "table" || p[1] == "ball"),
            "{pairs:?}"
        );
    }

    /// The corners of the cube [-0.5, 0.5]^3 times `side`, and its faces, two triangles each
    /// (the hull needs only the corners, not consistent windings).
    fn cube(side: f32) -> ([[f32; 3]; 8], Vec<[usize; 3]>) {
        let corners =
            std::array::from_fn(|i| std::array::from_fn(|k| side * (((i >> k) & 1) as f32 - 0.5)));
        let quads = [
            [0, 1, 3, 2],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 3, 7, 6],
            [0, 2, 6, 4],
            [1, 3, 7, 5],
        ];
        let faces = quads
            .iter()
            .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
            .collect();
        (corners, faces)
    }

    /// Writes a unit cube as `format`: binary STL; Wavefront OBJ with a material library it must
    /// not open; Collada in centimetres (a 100-unit cube, `<unit meter="0.01">`) under a
    /// translated node under a rotated one, so that only the unit and the nodes' transforms,
    /// composed in the right order, make it the unit cube.
    fn unit_cube(path: &std::path::Path, format: &str) {
        match format {
            "stl" => {
                let (corners, faces) = cube(1.0);
                let triangles: Vec<stl_io::Triangle> = faces
                    .iter()
                    .map(|t| stl_io::Triangle {
                        normal: stl_io::Normal::new([0.0; 3]),
                        vertices: t.map(|i| stl_io::Vertex::new(corners[i])),
                    })
                    .collect();
                let mut file = std::fs::File::create(path).unwrap();
                stl_io::write_stl(&mut file, triangles.iter()).unwrap();
            }
            "obj" => {
                let (corners, faces) = cube(1.0);
                let mut text = String::from("mtllib ../../../outside.mtl\n");
                for [x, y, z] in corners {
                    text += &format!("v {x} {y} {z}\n");
                }
                for [a, b, c] in faces {
                    text += &format!("f {} {} {}\n", a + 1, b + 1, c + 1);
                }
                std::fs::write(path, text).unwrap();
            }
            "dae" => {
                // Its vertices at 100 x (the cube + (1, 0, 0)); the inner node moves them back by
                // -100, then the outer turns the cube a quarter about z onto itself (turned
                // first, it would end at x = -100 instead).
                let (corners, faces) = cube(100.0);
                let positions: Vec<String> = corners
                    .iter()
                    .map(|[x, y, z]| format!("{} {y} {z}", x + 100.0))
                    .collect();
                let indices: Vec<String> = faces
                    .iter()
                    .map(|[a, b, c]| format!("{a} {b} {c}"))
                    .collect();
                let text = format!(
                    r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="0.01" name="centimeter"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="cube" name="cube"><mesh>
      <source id="cube-positions">
        <float_array id="cube-positions-array" count="24">{}</float_array>
        <technique_common><accessor source="#cube-positions-array" count="8" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="cube-vertices"><input semantic="POSITION" source="#cube-positions"/></vertices>
      <triangles count="12"><input semantic="VERTEX" source="#cube-vertices" offset="0"/><p>{}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="turn" name="turn"><rotate>0 0 1 90</rotate>
        <node id="cube-node" name="cube"><translate>-100 0 0</translate><instance_geometry url="#cube"/></node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"##,
                    positions.join(" "),
                    indices.join(" ")
                );
                std::fs::write(path, text).unwrap();
            }
            _ => unreachable!("a format the test writes"),
        }
    }

    #[test]
    fn a_mesh_collides_as_its_convex_hull_found_as_ros_packages_are() {
        // The hand's box (0.08 x 0.04 x 0.12) as a unit cube scaled to it, in each format, in
        // ROS's layout: pkg/urdf/arm.urdf names package://pkg/meshes/hand.FORMAT. Every pair's
        // clearance equals the box's, to GJK's tolerance on a polyhedron.
        let root = std::env::temp_dir().join(format!("mtlhrl-mesh-{}", std::process::id()));
        let (urdf_dir, mesh_dir) = (root.join("pkg/urdf"), root.join("pkg/meshes"));
        std::fs::create_dir_all(&urdf_dir).unwrap();
        std::fs::create_dir_all(&mesh_dir).unwrap();
        let urdf = urdf_dir.join("arm.urdf");
        let boxed = ArmConfig::default().description().unwrap();
        let cube = ArmGeometry::new(&boxed, &[], &[0.0; 5]).unwrap();
        let model = RigidBodyModel::new(&boxed, 9.81);
        let mut text = String::new();
        for format in ["stl", "obj", "dae"] {
            unit_cube(&mesh_dir.join(format!("hand.{format}")), format);
            text = ARM5DOF_URDF.replace(
                r#"<box size="0.08 0.04 0.12"/>"#,
                &format!(
                    r#"<mesh filename="package://pkg/meshes/hand.{format}" scale="0.08 0.04 0.12"/>"#
                ),
            );
            assert_ne!(text, ARM5DOF_URDF);
            std::fs::write(&urdf, &text).unwrap();
            let meshed = ArmDescription::from_urdf_file(&urdf, &Default::default()).unwrap();
            let mesh = ArmGeometry::new(&meshed, &[], &[0.0; 5]).unwrap();
            for k in 0..50 {
                let q: [f64; 5] =
                    std::array::from_fn(|i| 2.9 * ((k * (i + 2)) as f64 * 0.41).sin());
                let poses = model.link_poses(&q);
                let (meshed, boxed) = (mesh.clearances(&poses), cube.clearances(&poses));
                assert_eq!(meshed.len(), boxed.len());
                for (a, b) in meshed.iter().zip(boxed) {
                    assert_eq!(a.between, b.between);
                    assert!(
                        (a.distance - b.distance).abs() < 1e-6,
                        "{format}, q = {q:?}: {a:?} vs {b:?}"
                    );
                }
            }
        }
        // A missing file, a format it does not read, a Y-up Collada file and a broken one are
        // named (over HTTP, the service says the mesh as the URDF names it: api/limits.rs).
        let err = |text: String| {
            std::fs::write(&urdf, text).unwrap();
            let arm = ArmDescription::from_urdf_file(&urdf, &Default::default()).unwrap();
            ArmGeometry::new(&arm, &[], &[0.0; 5])
                .err()
                .unwrap()
                .to_string()
        };
        let missing = err(text.replace("meshes/hand.dae", "meshes/gone.stl"));
        assert!(
            missing.contains("link 'hand'") && missing.contains("cannot read"),
            "{missing}"
        );
        std::fs::write(mesh_dir.join("hand.ply"), "ply").unwrap();
        let ply = err(text.replace("meshes/hand.dae", "meshes/hand.ply"));
        assert!(ply.contains("only STL, OBJ and Collada"), "{ply}");
        let dae = std::fs::read_to_string(mesh_dir.join("hand.dae")).unwrap();
        std::fs::write(mesh_dir.join("up.dae"), dae.replace("Z_UP", "Y_UP")).unwrap();
        let up = err(text.replace("meshes/hand.dae", "meshes/up.dae"));
        assert!(up.contains("up_axis is Y_UP"), "{up}");
        std::fs::write(mesh_dir.join("broken.dae"), &dae[..dae.len() / 2]).unwrap();
        let broken = err(text.replace("meshes/hand.dae", "meshes/broken.dae"));
        assert!(broken.contains("not a readable dae file"), "{broken}");
        std::fs::remove_dir_all(&root).unwrap();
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
    fn without_an_srdf_the_pairs_touching_at_home_are_left_out_and_only_those() {
        // At home with the elbow folded (the pose above), the wrist overlaps the upper arm and
        // the hand reaches the base: exactly the link pairs at or below zero distance there are
        // left out, the ground's pairs kept. Only in the chain: an obstacle touching the arm at
        // home stays reported.
        let arm = ArmConfig::default().description().unwrap();
        let folded = [0.0, 0.0, 3.0, 0.0, 0.0];
        let ball = Obstacle {
            name: "ball".into(),
            xyz: [0.0, 0.0, 0.5],
            rpy: [0.0; 3],
            geometry: Primitive::Sphere { radius: 0.1 },
        };
        let upright = ArmGeometry::new(&arm, std::slice::from_ref(&ball), &[0.0; 5]).unwrap();
        let at_home = ArmGeometry::new(&arm, &[ball], &folded).unwrap();
        let poses = RigidBodyModel::new(&arm, 9.81).link_poses(&folded);
        let names = |all: &[Clearance]| -> std::collections::BTreeSet<[String; 2]> {
            all.iter().map(|c| c.between.clone()).collect()
        };
        let every = upright.clearances(&poses);
        let touching: std::collections::BTreeSet<_> = every
            .iter()
            .filter(|c| c.distance <= 0.0 && c.between[1] != GROUND && c.between[1] != "ball")
            .map(|c| c.between.clone())
            .collect();
        let kept = at_home.clearances(&poses);
        let left_out: std::collections::BTreeSet<_> =
            names(&every).difference(&names(&kept)).cloned().collect();
        assert_eq!(left_out, touching);
        assert!(touching.contains(&["upper_arm".to_string(), "wrist".to_string()]));
        assert!(pair(&kept, "upper_arm", "ball").distance < 0.0);
        assert!(kept.iter().any(|c| c.between[1] == GROUND));
        // With an SRDF, its pairs decide, not the home pose.
        let mut listed = arm.clone();
        listed.disabled_collisions = vec![["turret".into(), "forearm".into()]];
        let with_srdf = ArmGeometry::new(&listed, &[], &folded).unwrap();
        assert!(pair(&with_srdf.clearances(&poses), "upper_arm", "wrist").distance < 0.0);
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
