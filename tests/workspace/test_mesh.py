"""The workspace as a closed triangulated surface (``volume --mesh``).

Independent references: closedness and orientation by an edge count written here (every
directed edge once, its reverse once) and by trimesh's own checks; the enclosed volume by
trimesh's divergence theorem, against the evaluator's volume (to its tolerance), against
Monte Carlo with the null-space point test (its error bar), and against closed forms for
stacked polygons with holes, splits and loops that appear or vanish.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from cdpr_design import evaluate_workspace, load_robot, wrench_closure
from cdpr_design.orientations import orientation_set
from cdpr_design.workspace.mesh import RESOLUTION, surface_mesh, write_mesh
from cdpr_design.workspace.records import SliceRecord, Workspace
from tests.common import run_cli

trimesh = pytest.importorskip("trimesh")


def assert_closed_and_outward(vertices: np.ndarray, faces: np.ndarray) -> None:
    """Every directed edge exactly once and its reverse exactly once; positive volume."""
    edges = Counter()
    for a, b, c in faces.tolist():
        edges.update([(a, b), (b, c), (c, a)])
    assert max(edges.values()) == 1, "an edge is used twice in the same direction"
    assert all((b, a) in edges for a, b in edges), (
        "an edge without its opposite: the surface is open"
    )
    tm = trimesh.Trimesh(vertices=vertices, faces=faces, process=False)
    assert tm.is_watertight and tm.is_winding_consistent
    assert tm.volume > 0  # consistent and positive: the normals point outwards


def inside_all(robot, rotations, p: np.ndarray) -> np.ndarray:
    inside = np.ones(len(p), dtype=bool)
    for R in orientation_set(rotations):
        inside &= wrench_closure(robot, p, R)
    return inside


def flat_faces(robot, rotations) -> np.ndarray:
    """Heights [m] where >= 4 cables are horizontal (A_i,z = z + (R b_i)_z): there the
    float point test's margin vanishes, so it cannot referee points next to them."""
    out = []
    for R in orientation_set(rotations):
        h = np.sort(robot.base[:, 2] - (robot.platform @ R.T)[:, 2])
        for c in np.unique(np.round(h, 9)):
            if np.sum(abs(h - c) < 1e-9) >= 4:
                out.append(c)
    return np.array(out)


def assert_on_the_boundary(
    robot, rotations, vertices, faces, n: int = 2000, step: float = 1e-4
) -> None:
    """The surface is the WCW's boundary, with outward normals (the point test, away from
    flat faces and the z-extent's ends, where the float test's margin vanishes): within
    ``step`` (of the mesh's size) of every sampled vertex, along the axes and its normal
    (trimesh's vertex normals), lie positions inside and outside; the position along the
    normal is outside.  Against the normal is not always inside: at the cusps of 7-cable
    cross-sections the region is thinner than ``step``, so vertices that fail are tried
    again at ``step / 100``."""
    tm = trimesh.Trimesh(vertices=vertices, faces=faces, process=False)
    d = step * float(np.ptp(vertices, axis=0).max())
    ends = np.concatenate(
        [flat_faces(robot, rotations), [vertices[:, 2].min(), vertices[:, 2].max()]]
    )
    away = np.all(abs(vertices[:, 2, None] - ends[None, :]) > 2 * d, axis=1)
    k = np.random.default_rng(2).choice(
        np.flatnonzero(away), size=min(n, int(away.sum())), replace=False
    )
    assert len(k) >= min(n, len(vertices) // 4)
    v, nrm = vertices[k], tm.vertex_normals[k]
    moves = [nrm, -nrm] + [np.eye(3)[a] * sign for a in range(3) for sign in (1, -1)]

    def mixed(step):
        inside = np.array([inside_all(robot, rotations, v + step * m) for m in moves])
        return inside.any(axis=0) & ~inside.all(axis=0), inside

    on_boundary, inside = mixed(d)
    assert (~inside[0]).mean() >= 0.99, f"{inside[0].sum()} of {len(k)} normals point inwards"
    on_boundary |= mixed(d / 100)[0]  # the tips of cusps, thinner than d
    assert on_boundary.mean() >= 0.995, (
        f"{(~on_boundary).sum()} of {len(k)} vertices not on the boundary"
    )


def monte_carlo_volume(
    robot, rotations, box: np.ndarray, n: int, seed: int = 0
) -> tuple[float, float]:
    """Volume [m³] of the positions in the WCW at every
    rotation, inside ``box`` (2, 3), ± 1 sigma."""
    rng = np.random.default_rng(seed)
    p = rng.uniform(box[0], box[1], size=(n, 3))
    inside = np.ones(n, dtype=bool)
    for R in orientation_set(rotations):
        inside &= wrench_closure(robot, p, R)
    frac = inside.mean()
    size = float(np.prod(box[1] - box[0]))
    return frac * size, size * np.sqrt(frac * (1 - frac) / n)


# -- real robots ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def ipanema():
    robot = load_robot("IPAnema 2")
    return robot, evaluate_workspace(robot, None, tol=1e-4, margin_samples=0)


@pytest.mark.parametrize(
    "name, rotations, tol",
    [
        ("IPAnema 2", None, 1e-4),
        ("Example spatial cross_8_cables", None, 1e-4),
        ("Example spatial basic_7_cables", None, 1e-4),
    ],
)
def test_mesh_is_closed_and_holds_the_evaluators_volume(name, rotations, tol, ipanema):
    robot = load_robot(name)
    ws = (
        ipanema[1]
        if name == "IPAnema 2"
        else evaluate_workspace(robot, rotations, tol=tol, margin_samples=0)
    )
    mesh = surface_mesh(ws, robot)
    assert_closed_and_outward(mesh.vertices, mesh.faces)
    volume = trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, process=False).volume
    assert volume == pytest.approx(mesh.volume, rel=1e-12)
    assert abs(volume - ws.volume) <= tol * ws.volume, (volume, ws.volume)
    # the solid the mesh encloses against the point test, in the mesh's bounding box
    lo, hi = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    pad = 0.02 * (hi - lo)
    mc, sigma = monte_carlo_volume(robot, ws.orientations, np.array([lo - pad, hi + pad]), 200_000)
    assert abs(volume - mc) <= 4 * sigma, (volume, mc, sigma)
    assert_on_the_boundary(robot, ws.orientations, mesh.vertices, mesh.faces)
    # the vertices are traced boundary points: the mesh spans the workspace's bounding box, to
    # the mesh's resolution (RESOLUTION of the largest coordinate: merged points, heights kept
    # apart); in z, it reaches at least every cross-section 10 resolutions wide (a sliver
    # narrower than the resolution at an end of the z-extent, 6e-7 m wide on basic_7_cables,
    # has no distinct vertices)
    atol = 10 * RESOLUTION * np.abs(ws.bbox).max()
    assert lo[:2] == pytest.approx(ws.bbox[0][:2], abs=atol) and hi[:2] == pytest.approx(
        ws.bbox[1][:2], abs=atol
    )
    wide = [
        r.z
        for r in ws.slices
        if r.area > 0 and min(np.ptp(np.concatenate([p for p, _, _ in r.loops]), axis=0)) > atol
    ]
    assert (
        ws.bbox[0][2] - atol <= lo[2] <= min(wide) + atol
        and max(wide) - atol <= hi[2] <= ws.bbox[1][2] + atol
    )


def test_mesh_of_an_orientation_set():
    """The set's own cross-sections (orientation -1) make the surface; Monte Carlo tests
    each position at every orientation of the set."""
    robot = load_robot("Example spatial basic_7_cables")
    ws = evaluate_workspace(robot, np.array([np.eye(3), _rz(5.0)]), tol=1e-3, margin_samples=0)
    mesh = surface_mesh(ws, robot)
    assert_closed_and_outward(mesh.vertices, mesh.faces)
    assert abs(mesh.volume - ws.volume) <= 1e-3 * ws.volume
    lo, hi = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    mc, sigma = monte_carlo_volume(
        robot,
        ws.orientations,
        np.array([lo - 0.02 * (hi - lo), hi + 0.02 * (hi - lo)]),
        200_000,
        seed=1,
    )
    assert abs(mesh.volume - mc) <= 4 * sigma, (mesh.volume, mc, sigma)
    assert_on_the_boundary(robot, ws.orientations, mesh.vertices, mesh.faces)


def _rz(deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


# -- topology, on stacked polygons with closed-form volumes ------------------------------
def _square(x0, x1, y0, y1, per_side: int, hole: bool = False) -> np.ndarray:
    """A rectangle's boundary from its lower-left corner, ``per_side`` points per side,
    counter-clockwise (clockwise for a hole)."""
    t = np.arange(per_side) / per_side
    pts = np.concatenate(
        [
            np.column_stack([x0 + (x1 - x0) * t, np.full(per_side, y0)]),
            np.column_stack([np.full(per_side, x1), y0 + (y1 - y0) * t]),
            np.column_stack([x1 - (x1 - x0) * t, np.full(per_side, y1)]),
            np.column_stack([np.full(per_side, x0), y1 - (y1 - y0) * t]),
        ]
    )
    return pts[::-1] if hole else pts


def _workspace(levels) -> Workspace:
    """A Workspace of one orientation whose cross-sections
    are ``levels``: [(z, [(points, hole)])]."""
    import shapely

    slices = []
    for z, loops in levels:
        area = sum(shapely.Polygon(p).area * (-1 if h else 1) for p, h in loops)
        slices.append(
            SliceRecord(
                0,
                float(z),
                float(area),
                tuple((p, h, np.array(["x"] * len(p), dtype=object)) for p, h in loops),
            )
        )
    return Workspace(
        robot="stack",
        orientations=np.eye(3)[None],
        tol=1e-4,
        volume=1.0,
        volume_error=0.0,
        orientation_volumes=np.array([1.0]),
        z_range=(levels[0][0], levels[-1][0]),
        orientation_z_ranges=[None],
        profile={},
        centroid=None,
        bbox=None,
        components=1,
        holes=0,
        mean_margin=None,
        slices=slices,
    )


def test_hole_appearing_and_vanishing_with_point_counts_that_differ_between_heights():
    """A 2 × 2 square prism of height 1 with a 0.6 × 0.6 hole from z = 0.3 to 0.7; every
    height has its own number of points per side: V = 4 - 0.36 × 0.4 exactly."""
    levels = []
    for k, z in enumerate(np.linspace(0, 1, 11)):
        loops = [(_square(-1, 1, -1, 1, 3 + k), False)]
        if 0.3 - 1e-9 <= z <= 0.7 + 1e-9:
            loops.append((_square(-0.3, 0.3, -0.3, 0.3, 2 + (k % 3), hole=True), True))
        levels.append((z, loops))
    mesh = surface_mesh(_workspace(levels))
    assert_closed_and_outward(mesh.vertices, mesh.faces)
    assert mesh.volume == pytest.approx(4 - 0.36 * 0.4, rel=1e-12)
    assert mesh.capped == ()


@pytest.mark.parametrize("flip", [False, True])
def test_a_loop_splitting_in_two_is_capped_on_both_sides(flip):
    """One 2 × 1 rectangle up to z = 0.5, two 0.9 × 1 rectangles from z = 0.51: the split is
    capped, the slab between the two heights left out: V = 2 × 0.5 + 2 × 0.9 × 0.49.
    Flipped in z, the same as two loops merging into one."""
    zs = [0.0, 0.25, 0.5, 0.51, 0.75, 1.0]
    levels = []
    for z in zs:
        if z <= 0.5:
            loops = [(_square(-1, 1, -0.5, 0.5, 4), False)]
        else:
            loops = [
                (_square(-1, -0.1, -0.5, 0.5, 3), False),
                (_square(0.1, 1, -0.5, 0.5, 5), False),
            ]
        levels.append((1 - z if flip else z, loops))
    mesh = surface_mesh(_workspace(sorted(levels, key=lambda lv: lv[0])))
    assert_closed_and_outward(mesh.vertices, mesh.faces)
    assert mesh.volume == pytest.approx(2 * 0.5 + 2 * 0.9 * 0.49, rel=1e-12)
    assert len(mesh.capped) == 1 and sorted(mesh.capped[0]) == pytest.approx(
        sorted([1 - 0.5, 1 - 0.51] if flip else [0.5, 0.51])
    )


def test_a_component_appearing_and_a_loop_seen_at_one_height_only():
    """A second prism from z = 0.4 to 0.8 beside the first (capped at its ends), and a
    third loop at z = 0.2 only (no volume: left out, not a doubled sheet)."""
    levels = []
    for z in np.linspace(0, 1, 6):
        loops = [(_square(0, 1, 0, 1, 2), False)]
        if 0.4 - 1e-9 <= z <= 0.8 + 1e-9:
            loops.append((_square(2, 3, 0, 2, 3), False))
        if abs(z - 0.2) < 1e-9:
            loops.append((_square(5, 6, 0, 1, 2), False))
        levels.append((z, loops))
    mesh = surface_mesh(_workspace(levels))
    assert_closed_and_outward(mesh.vertices, mesh.faces)
    assert mesh.volume == pytest.approx(1.0 + 2.0 * 0.4, rel=1e-12)
    assert mesh.vertices[:, 0].max() <= 3.0


def test_circles_with_different_point_counts_are_joined_between_their_polygons():
    """A cylinder whose circle has 40 points at the bottom and 160 at the top: the mesh's
    volume lies between the two polygons' prisms, and is close to π r² h."""

    def circle(n, phase):
        t = 2 * np.pi * (np.arange(n) / n + phase)
        return np.column_stack([np.cos(t), np.sin(t)])

    mesh = surface_mesh(
        _workspace([(0.0, [(circle(40, 0.0), False)]), (1.0, [(circle(160, 0.3), False)])])
    )
    assert_closed_and_outward(mesh.vertices, mesh.faces)
    a40, a160 = (
        20 * np.sin(2 * np.pi / 40),
        80 * np.sin(2 * np.pi / 160),
    )  # polygon areas n/2 sin(2π/n)
    assert a40 < mesh.volume < a160
    assert mesh.volume == pytest.approx(np.pi, rel=3e-3)


# -- the command line -----------------------------------------------------------------
@pytest.mark.parametrize("suffix", [".stl", ".ply", ".obj"])
def test_volume_mesh_writes_a_closed_surface(tmp_path, capsys, suffix):
    """Read back by trimesh's own readers (which weld STL's per-triangle vertices by
    position): still closed, and the evaluator's volume to its tolerance."""
    import json

    out = tmp_path / f"ws{suffix}"
    code, stdout, err = run_cli(
        capsys,
        "volume",
        "Example spatial cross_8_cables",
        "--tol",
        "1e-3",
        "--mesh",
        out,
        "--json",
    )
    assert code == 0, err
    summary = json.loads(stdout)
    assert summary["mesh"]["file"] == str(out) and summary["mesh"]["triangles"] > 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]  # no temporary file left
    loaded = trimesh.load(out, force="mesh")
    assert loaded.is_watertight and loaded.is_winding_consistent
    assert len(loaded.faces) == summary["mesh"]["triangles"]
    assert loaded.volume == pytest.approx(summary["volume"], rel=1e-3)
    assert loaded.volume == pytest.approx(
        summary["mesh"]["volume"], rel=1e-6
    )  # float32 in STL and PLY


def test_volume_mesh_prints_what_it_wrote(tmp_path, capsys):
    out = tmp_path / "ws.stl"
    code, stdout, err = run_cli(
        capsys, "volume", "Example spatial cross_8_cables", "--tol", "1e-2", "--mesh", out
    )
    assert code == 0, err
    assert f"mesh written to {out}: " in stdout and "relative to the evaluator's" in stdout


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["IPAnema 2", "--mesh", "ws.step"], "--mesh: expected a .obj or .ply or .stl file name"),
        (["IPAnema 2", "--z-range", "20", "21", "--mesh", "ws.stl"], "the workspace is empty"),
    ],
)
def test_volume_mesh_bad_input(tmp_path, capsys, argv, fragment):
    argv = [str(tmp_path / a) if a.startswith("ws.") else a for a in argv]
    code, out, err = run_cli(capsys, "volume", *argv, "--slices-out", str(tmp_path / "s.parquet"))
    assert (
        code == 2
        and not out
        and err.count("\n") == 1
        and "Traceback" not in err
        and fragment in err
    ), err
    assert not list(tmp_path.iterdir())  # no file at all, not even the slices


def test_write_mesh_rejects_an_empty_mesh(tmp_path, ipanema):
    from cdpr_design.errors import InputError

    mesh = surface_mesh(ipanema[1])
    with pytest.raises(InputError, match="expected a"):
        write_mesh(mesh, tmp_path / "x.dxf")
    empty = surface_mesh(_workspace([(0.0, [])]))
    with pytest.raises(InputError, match="empty"):
        write_mesh(empty, tmp_path / "x.stl")
    assert not list(tmp_path.iterdir())
