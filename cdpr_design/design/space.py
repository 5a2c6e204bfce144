"""Design spaces: parameters <-> robots for anchor-layout optimisation.

A :class:`DesignSpace` places ``m`` cables in a frame box and a platform box [m].  Every
point is written in the box's normalised coordinates ``u`` in [0, 1]^3 (``lo + u (hi - lo)``);
a mirror symmetry maps ``u_x -> 1 - u_x`` (plane ``x`` = frame centre) and/or ``u_y -> 1 - u_y``
and acts on the whole cable, base anchor and platform attachment alike.  The cables come in
orbits of the symmetry group (1, 2 or 4 cables); each orbit is described by the parameters of
its first cable (the generator):

base anchors (``base``)
    ``"posts"``  on the four vertical edges of the frame, the height ``h`` along the edge;
    ``"faces"``  on the four side faces, the position ``s`` along the face and the height ``h``;
    ``"free"``   anywhere in the frame box, ``x, y, z`` (in the symmetric half for mirrored
    orbits).
platform attachments (``attach``)
    ``"free"``   anywhere in the platform box, ``x, y, z``;
    ``"corners"`` one of the eight corners of the platform box (a categorical parameter).

The layout rule per ``m``: generator ``j`` takes post (face) ``j mod 4`` of those its symmetry
leaves to generators (the quadrant ``u_x, u_y >= 1/2`` for ``"xy"``), so the cables are spread
evenly over the posts.  An optional ``frame_scale`` parameter scales the frame box about its
centre in x and y (for objectives that trade volume against frame size).

All parameters are floats in [0, 1] (normalised) except ``frame_scale`` (its bounds) and the
corner choices (0..7).  Names: ``base{j}_h``, ``base{j}_s``, ``base{j}_x`` ..., ``attach{j}_x``
..., ``attach{j}_corner``, ``frame_scale``.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import StudyFileError
from ..robot import MIN_CABLES, Robot
from .orientation_space import OrientationSpace
from .parameter import Parameter, is_numbers

__all__ = ["Parameter", "DesignSpace", "fit_to_boxes", "BASE_MODES", "ATTACH_MODES", "SYMMETRIES"]

BASE_MODES = ("posts", "faces", "free")
ATTACH_MODES = ("free", "corners")
#: symmetry name -> group elements, each a (flip_x, flip_y) pair; the identity first.
SYMMETRIES = {
    "none": ((False, False),),
    "x": ((False, False), (True, False)),
    "y": ((False, False), (False, True)),
    "xy": ((False, False), (True, False), (False, True), (True, True)),
}
#: posts (u_x, u_y) in the order generators take them, per symmetry (only the half
#: or quadrant the symmetry leaves to generators).
_POSTS = {
    "none": ((1, 1), (0, 1), (0, 0), (1, 0)),
    "x": ((1, 1), (1, 0)),
    "y": ((1, 1), (0, 1)),
    "xy": ((1, 1),),
}
#: side faces (axis fixed, value) in the order generators take them.
_FACES = {
    "none": ((0, 1), (1, 1), (0, 0), (1, 0)),
    "x": ((0, 1), (1, 1), (1, 0)),
    "y": ((1, 1), (0, 1), (0, 0)),
    "xy": ((0, 1), (1, 1)),
}
_CORNERS = np.array([[(c >> 0) & 1, (c >> 1) & 1, (c >> 2) & 1] for c in range(8)], dtype=float)


def _flip(u: np.ndarray, g) -> np.ndarray:
    """Apply the mirror ``g`` = (flip_x, flip_y) to normalised points (..., 3)."""
    u = np.array(u, dtype=float)
    if g[0]:
        u[..., 0] = 1.0 - u[..., 0]
    if g[1]:
        u[..., 1] = 1.0 - u[..., 1]
    return u


class DesignSpace:
    """Parameters -> :class:`Robot` for ``m`` cables in a frame box (see the module docstring).

    Parameters
    ----------
    m : int
        Cable count, 7..12.
    frame, platform : array_like (2, 3) [m]
        Boxes ``[min, max]`` of the base anchors and of the platform attachments.
    base, attach, symmetry : str
        Layout modes, see :data:`BASE_MODES`, :data:`ATTACH_MODES`, :data:`SYMMETRIES`.
    frame_scale : (low, high), optional
        Bounds of a parameter scaling the frame box in x and y about its centre.
    orientations : OrientationSpace, optional
        The study's orientation set, whose parameters (if any) follow the anchors'
        (default: the identity).
    where : str
        Names the study file and table in error messages.
    """

    def __init__(
        self,
        m: int,
        frame,
        platform,
        *,
        base: str = "posts",
        attach: str = "free",
        symmetry: str = "none",
        frame_scale=None,
        orientations=None,
        where: str = "design",
    ):
        self.where = where
        self.orientations = OrientationSpace(None, where) if orientations is None else orientations
        if isinstance(m, bool) or not isinstance(m, int) or not MIN_CABLES <= m <= 12:
            raise StudyFileError(
                f"{where}: 'm': expected a cable count from {MIN_CABLES} to 12, got {m!r}"
            )
        for key, value, allowed in (
            ("base", base, BASE_MODES),
            ("attach", attach, ATTACH_MODES),
            ("symmetry", symmetry, tuple(SYMMETRIES)),
        ):
            if value not in allowed:
                raise StudyFileError(
                    f"{where}: '{key}': expected one of {', '.join(allowed)}, got {value!r}"
                )
        group = SYMMETRIES[symmetry]
        if m % len(group):
            raise StudyFileError(
                f"{where}: 'symmetry': {symmetry!r} ties cables in groups of {len(group)}, "
                f"but m = {m} is not a multiple of {len(group)}"
            )
        self.m, self.base_mode, self.attach_mode, self.symmetry = m, base, attach, symmetry
        self.frame = np.asarray(frame, dtype=float)
        self.platform = np.asarray(platform, dtype=float)
        self.group = group
        self.n_orbits = m // len(group)
        self.frame_scale = None
        if frame_scale is not None:
            fs = frame_scale
            if not is_numbers(fs, 2) or not 0 < fs[0] < fs[1] or not all(map(math.isfinite, fs)):
                raise StudyFileError(
                    f"{where}: 'frame_scale': expected [low, high] with 0 < low < high, got {fs!r}"
                )
            self.frame_scale = (float(fs[0]), float(fs[1]))
        self.parameters = self._parameters()

    # -- parameters ---------------------------------------------------------------------
    def _half(self) -> tuple[float, float]:
        """Lower bounds of free generator coordinates u_x, u_y (1/2 where mirrored)."""
        flips = np.array(self.group).any(axis=0)
        return (0.5 if flips[0] else 0.0, 0.5 if flips[1] else 0.0)

    def _parameters(self) -> tuple[Parameter, ...]:
        lx, ly = self._half()
        out = []
        for j in range(self.n_orbits):
            if self.base_mode == "posts":
                out.append(Parameter(f"base{j}_h"))
            elif self.base_mode == "faces":
                axis, _ = _FACES[self.symmetry][j % len(_FACES[self.symmetry])]
                along = 1 - axis  # the horizontal coordinate free on the face
                out += [Parameter(f"base{j}_s", (lx, ly)[along]), Parameter(f"base{j}_h")]
            else:
                out += [
                    Parameter(f"base{j}_x", lx),
                    Parameter(f"base{j}_y", ly),
                    Parameter(f"base{j}_z"),
                ]
            if self.attach_mode == "free":
                out += [Parameter(f"attach{j}_{c}") for c in "xyz"]
            else:
                out.append(Parameter(f"attach{j}_corner", choices=tuple(range(8))))
        if self.frame_scale is not None:
            out.append(Parameter("frame_scale", *self.frame_scale))
        return tuple(out) + self.orientations.parameters

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    @property
    def orientation_names(self) -> tuple[str, ...]:
        """The parameters of the orientation set (none of them moves an anchor)."""
        return self.orientations.names

    def rotations(self, params: dict) -> np.ndarray:
        """The orientation set (n, 3, 3) of ``params``."""
        return self.orientations.rotations(params)

    def check(self, params: dict) -> None:
        """Raise :class:`StudyFileError` unless ``params`` holds every parameter within bounds."""
        missing = [n for n in self.names if n not in params]
        if missing:
            raise StudyFileError(f"{self.where}: missing parameters {missing}")
        for p in self.parameters:
            v = params[p.name]
            ok = (
                v in p.choices
                if p.choices
                else (isinstance(v, (int, float)) and p.low <= v <= p.high)
            )
            if not ok:
                raise StudyFileError(
                    f"{self.where}: parameter {p.name!r} = {v!r} outside its bounds"
                )

    # -- parameters -> robot --------------------------------------------------------------
    def generators(self, params: dict) -> tuple[np.ndarray, np.ndarray]:
        """Normalised base and platform points (n_orbits, 3) of the generator cables."""
        ub = np.zeros((self.n_orbits, 3))
        vb = np.zeros((self.n_orbits, 3))
        for j in range(self.n_orbits):
            if self.base_mode == "posts":
                px, py = _POSTS[self.symmetry][j % len(_POSTS[self.symmetry])]
                ub[j] = (px, py, params[f"base{j}_h"])
            elif self.base_mode == "faces":
                axis, side = _FACES[self.symmetry][j % len(_FACES[self.symmetry])]
                ub[j, axis], ub[j, 1 - axis], ub[j, 2] = (
                    side,
                    params[f"base{j}_s"],
                    params[f"base{j}_h"],
                )
            else:
                ub[j] = [params[f"base{j}_{c}"] for c in "xyz"]
            if self.attach_mode == "free":
                vb[j] = [params[f"attach{j}_{c}"] for c in "xyz"]
            else:
                vb[j] = _CORNERS[int(params[f"attach{j}_corner"])]
        return ub, vb

    def frame_box(self, params: dict) -> np.ndarray:
        """The (possibly scaled) frame box (2, 3) [m]."""
        box = self.frame.copy()
        if self.frame_scale is not None:
            c = box.mean(axis=0)
            s = float(params["frame_scale"])
            box[:, :2] = c[:2] + s * (box[:, :2] - c[:2])
        return box

    def points(self, params: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Base anchors (m, 3), platform attachments (m,
        3) and frame box (2, 3) of ``params`` [m]."""
        ub, vb = self.generators(params)
        frame = self.frame_box(params)
        u = np.stack([_flip(ub, g) for g in self.group], axis=1).reshape(-1, 3)
        v = np.stack([_flip(vb, g) for g in self.group], axis=1).reshape(-1, 3)
        return (
            frame[0] + u * (frame[1] - frame[0]),
            self.platform[0] + v * (self.platform[1] - self.platform[0]),
            frame,
        )

    def robot(self, params: dict, name: str = "design") -> Robot:
        """The robot of ``params``; cables ordered orbit by orbit, generator first [m].

        Raises :class:`~cdpr_design.errors.RobotFileError` for a degenerate design
        (two identical cables).
        """
        base, plat, frame = self.points(params)
        return Robot(
            base=base, platform=plat, name=name, frame=frame, origin=f"{self.where} ({name})"
        )

    def frame_volume(self, params: dict) -> float:
        """Volume of the frame box [m³]."""
        return float(np.prod(np.diff(self.frame_box(params), axis=0)))

    # -- robot -> parameters (baselines) ------------------------------------------------
    def project(self, robot: Robot) -> tuple[dict, float]:
        """Parameters whose robot is near ``robot`` (same m), and the RMS cable distance [m].

        The orientation parameters take their nominal values (no mounting rotation, the
        largest tilt of the range: :meth:`OrientationSpace.nominal`).

        Each orbit takes one of the robot's cables as its generator, chosen by an optimal
        assignment on the cost of the generator's own projection plus the distance of its
        mirror images to the robot's nearest cables; the RMS distance is then measured
        after matching every design cable to a robot cable (0 when the robot fits the
        design space, as a symmetric library robot does).
        """
        from scipy.optimize import linear_sum_assignment

        if robot.m != self.m:
            raise StudyFileError(
                f"{self.where}: baseline {robot.name!r} has {robot.m} cables, the design {self.m}"
            )
        frame = self.frame_box({"frame_scale": 1.0}) if self.frame_scale else self.frame
        scale = np.concatenate([frame[1] - frame[0], self.platform[1] - self.platform[0]])
        uv = np.concatenate(
            [
                (robot.base - frame[0]) / (frame[1] - frame[0]),
                (robot.platform - self.platform[0]) / (self.platform[1] - self.platform[0]),
            ],
            axis=1,
        )
        cost = np.zeros((self.m, self.n_orbits))
        fits = {}
        for j in range(self.n_orbits):
            for i in range(self.m):
                fits[i, j] = p = self._nearest(j, uv[i, :3], uv[i, 3:])
                gen = np.concatenate(self.generators_of(j, p))
                images = [
                    np.concatenate([_flip(gen[:3], g), _flip(gen[3:], g)]) for g in self.group
                ]
                cost[i, j] = sum(
                    np.min(np.sum(((uv - im) * scale) ** 2, axis=1)) for im in images[1:]
                ) + np.sum(((uv[i] - gen) * scale) ** 2)
        rows, cols = linear_sum_assignment(cost)
        params = {key: value for i, j in zip(rows, cols) for key, value in fits[i, j].items()}
        params.update(self.orientations.nominal())
        if self.frame_scale is not None:
            params["frame_scale"] = float(np.clip(1.0, *self.frame_scale))
        base, plat, _ = self.points(params)
        d2 = np.sum((base[:, None] - robot.base[None]) ** 2, axis=-1) + np.sum(
            (plat[:, None] - robot.platform[None]) ** 2, axis=-1
        )
        r, c = linear_sum_assignment(d2)
        return params, float(np.sqrt(np.mean(d2[r, c])))

    def _nearest(self, j: int, u: np.ndarray, v: np.ndarray) -> dict:
        """Generator parameters of orbit ``j`` nearest to the normalised points ``u``, ``v``."""
        lx, ly = self._half()
        out = {}
        if self.base_mode == "posts":
            out[f"base{j}_h"] = float(np.clip(u[2], 0, 1))
        elif self.base_mode == "faces":
            axis, _ = _FACES[self.symmetry][j % len(_FACES[self.symmetry])]
            out[f"base{j}_s"] = float(np.clip(u[1 - axis], (lx, ly)[1 - axis], 1))
            out[f"base{j}_h"] = float(np.clip(u[2], 0, 1))
        else:
            for c, x, low in zip("xyz", u, (lx, ly, 0.0)):
                out[f"base{j}_{c}"] = float(np.clip(x, low, 1))
        if self.attach_mode == "free":
            for c, x in zip("xyz", v):
                out[f"attach{j}_{c}"] = float(np.clip(x, 0, 1))
        else:
            out[f"attach{j}_corner"] = int(np.argmin(np.sum((_CORNERS - v) ** 2, axis=1)))
        return out

    def generators_of(self, j: int, p: dict) -> tuple[np.ndarray, np.ndarray]:
        """Normalised generator points of orbit ``j`` from its own parameters ``p``."""
        full = {name: 0.0 for name in self.names if not name.endswith("_corner")}
        full.update({name: 0 for name in self.names if name.endswith("_corner")})
        full.update(p)
        ub, vb = self.generators(full)
        return ub[j], vb[j]


def fit_to_boxes(robot: Robot, frame, platform) -> Robot:
    """``robot`` mapped axis by axis so its anchors' and attachments' boxes fill ``frame`` and
    ``platform``.

    An axis along which the robot's points are all equal keeps their value relative to the
    box centre unchanged.  Used for baselines: a library robot fitted to a study's frame.
    """

    def fit(points, box):
        lo, hi = points.min(axis=0), points.max(axis=0)
        span = hi - lo
        c_box, c_pts = (box[0] + box[1]) / 2, (lo + hi) / 2
        scale = np.where(span > 1e-12, (box[1] - box[0]) / np.where(span > 1e-12, span, 1.0), 1.0)
        return c_box + (points - c_pts) * scale

    return Robot(
        base=fit(robot.base, np.asarray(frame)),
        platform=fit(robot.platform, np.asarray(platform)),
        name=f"{robot.name} (fitted)",
        source=robot.source,
        frame=np.asarray(frame),
        origin=robot.origin,
    )
