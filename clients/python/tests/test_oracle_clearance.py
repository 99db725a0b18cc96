"""The served clearance against an independent collision library: coal (hpp-fcl's successor,
which comes with Pinocchio) computes the distance between the UR5's collision meshes, as their
convex hulls (the service reads each STL mesh as its convex hull), at 50 random configurations,
and every link-link pair the service reports must agree.

Pinocchio reads the URDF and its meshes itself; a body of the service is a moving link with the
links welded to it (the UR5's `world` holds `base_link`, its `wrist_3_link` holds `ee_link`), so a
pair's distance is the least over the two bodies' shapes. Tolerance: 1e-6 m, the issue's for
convex shapes: both sides run GJK on the same polytopes to ~1e-9; a mis-posed shape or a wrong
hull is off by millimetres. Pairs in contact (distance <= 1 mm) compare penetration depths,
which the two estimate differently (EPA), and are left out; the ground pairs are a plane's, left
to tests/it/arm_plant.rs.
"""

import pathlib
import xml.etree.ElementTree as ElementTree

import numpy as np

from mtlhrl_client import Client

import coal  # noqa: E402  (comes with pin, the test extras have it)
import pinocchio as pin  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
URDF = ROOT / "urdf/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
POINTS = 50


def body_of_link(urdf):
    """Each link's body: itself below a moving joint (or at the root), else its parent's."""
    robot = ElementTree.parse(urdf).getroot()
    parent = {j.find("child").get("link"): (j.find("parent").get("link"), j.get("type")) for j in robot.findall("joint")}

    def body(link):
        while link in parent and parent[link][1] == "fixed":
            link = parent[link][0]
        return link

    return {link.get("name"): body(link.get("name")) for link in robot.findall("link")}


def test_link_clearances_are_coals(server):
    model = pin.buildModelFromUrdf(str(URDF))
    geometry = pin.buildGeomFromUrdf(model, str(URDF), pin.COLLISION, package_dirs=[str(ROOT / "urdf")])
    data, geometry_data = model.createData(), geometry.createData()
    bodies = body_of_link(URDF)
    shapes = []
    for g in geometry.geometryObjects:
        shape = g.geometry
        if isinstance(shape, coal.BVHModelBase):
            shape.buildConvexHull(True, "Qt")
            shape = shape.convex
        shapes.append((bodies[model.frames[g.parentFrame].name], shape))
    rng = np.random.default_rng(5)
    q = rng.uniform(model.lowerPositionLimit, model.upperPositionLimit, size=(POINTS, model.nq))
    reply = Client(server).kinematics("arm", q.tolist(), config={"robot": "ur5", "contacts": "report"})
    request, result = coal.DistanceRequest(), coal.DistanceResult()
    compared, worst = 0, 0.0
    for k in range(POINTS):
        pin.forwardKinematics(model, data, q[k])
        pin.updateGeometryPlacements(model, data, geometry, geometry_data)
        placements = geometry_data.oMg
        for pair in reply["clearances"][k]:
            a, b = pair["between"]
            if b == "ground" or pair["distance"] <= 1e-3:
                continue
            theirs = np.inf
            for i, (body_i, shape_i) in enumerate(shapes):
                for j, (body_j, shape_j) in enumerate(shapes):
                    if body_i == a and body_j == b:
                        result.clear()
                        pose_i, pose_j = (coal.Transform3s(p.rotation, p.translation) for p in (placements[i], placements[j]))
                        d = coal.distance(shape_i, pose_i, shape_j, pose_j, request, result)
                        theirs = min(theirs, d)
            assert np.isfinite(theirs), f"no shapes for {a}-{b}"
            worst = max(worst, abs(pair["distance"] - theirs))
            compared += 1
    print(f"ur5: {compared} link-link distances, worst gap to coal {worst:.1e} m")
    assert compared >= 200, compared
    assert worst < 1e-6, worst
