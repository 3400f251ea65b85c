"""The camera: its orientation in the observer's frame and the pixel ↔ direction projections.

Directions are unit 3-vectors pointing to where light seems to come from. A camera basis is a 3×3
matrix whose columns are the screen's right, up and forward directions, expressed in the observer's
local axes (e_r, e_t, e_n) of docs/physics.md (right = forward × up, so its determinant is −1).
Pixel coordinates are continuous: (0, 0) is the top-left corner of the image, pixel (i, j) has
its centre at (i + ½, j + ½); pixels are square.
"""

from __future__ import annotations

import numpy as np

from relviz.physics.optics import E_R

LOOKS = ("hole", "away", "forward", "backward", "left", "right", "up", "down")
PROJECTIONS = ("stereographic", "rectilinear")
MAX_FOV = {"stereographic": 359.0, "rectilinear": 170.0}

E_T = np.array([0.0, 1.0, 0.0])
E_N = np.array([0.0, 0.0, 1.0])


def _basis(forward, up) -> np.ndarray:
    """Columns (right, up, forward) with up made orthogonal to forward (Gram–Schmidt)."""
    forward = np.asarray(forward, dtype=float)
    forward = forward / np.linalg.norm(forward)
    up = np.asarray(up, dtype=float) - np.dot(up, forward) * forward
    up = up / np.linalg.norm(up)
    right = np.cross(forward, up)
    return np.column_stack([right, up, forward])


def _rotation(axis, angle) -> np.ndarray:
    """Rotation matrix by `angle` (rad) about the unit `axis` (Rodrigues)."""
    axis = np.asarray(axis, dtype=float)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


def look_basis(look: str, motion=E_T, yaw=0.0, pitch=0.0, roll=0.0) -> np.ndarray:
    """Camera basis for a named view plus offsets in degrees.

    `motion` is the direction of motion in the observer's local axes (forward/backward/left/right
    are taken relative to it, and must not be radial for left/right/up/down to be well defined; a
    radial motion uses e_t as its sideways axis). The "up" of every view is the orbit normal
    e_n when it is not along the view. Offsets: yaw turns right about up, pitch tilts up about right,
    roll turns the image clockwise about forward, applied in that order.
    """
    if look not in LOOKS:
        raise ValueError(f"look: unknown view {look!r}; expected one of {', '.join(LOOKS)}")
    motion = np.asarray(motion, dtype=float)
    motion = motion / np.linalg.norm(motion)
    side = np.cross(motion, E_N)
    if np.linalg.norm(side) < 1e-9:  # motion along the normal: use e_r as the second axis
        side = np.cross(motion, E_R)
    side /= np.linalg.norm(side)
    normal = np.cross(side, motion)  # e_n, or its replacement, orthogonal to the motion
    forward, up = {
        "hole": (-E_R, E_N),
        "away": (E_R, E_N),
        "forward": (motion, normal),
        "backward": (-motion, normal),
        "right": (side, normal),
        "left": (-side, normal),
        "up": (normal, -motion),
        "down": (-normal, motion),
    }[look]
    basis = _basis(forward, up)
    basis = _rotation(basis[:, 1], -np.radians(yaw)) @ basis
    basis = _rotation(basis[:, 0], np.radians(pitch)) @ basis
    basis = _rotation(basis[:, 2], -np.radians(roll)) @ basis
    return basis


def _check_view(fov: float, projection: str) -> None:
    if projection not in PROJECTIONS:
        raise ValueError(f"projection: unknown {projection!r}; expected one of {', '.join(PROJECTIONS)}")
    if not (0.0 < fov <= MAX_FOV[projection]):
        raise ValueError(f"fov: must be in (0, {MAX_FOV[projection]}] degrees for {projection} (got {fov})")


def _plane_scale(fov: float, projection: str) -> float:
    """Image-plane coordinate of the horizontal edge: tan(fov/4) stereographic, tan(fov/2) rectilinear."""
    half = np.radians(fov) / 2.0
    return float(np.tan(half / 2.0) if projection == "stereographic" else np.tan(half))


def pixel_to_direction(px, py, width: int, height: int, fov: float, projection: str = "stereographic"):
    """Camera-frame unit directions (x right, y up, z forward) of continuous pixel coordinates.

    Stereographic: a point at plane radius ρ = tan(α/2) is seen at angle α from the centre, so the
    circular silhouette stays a circle (paper eqs. 4–5; the paper's printed scale factor cos(α/2)/C
    is garbled: the horizontal edge at α = fov/2 needs the scale 2 tan(fov/4)/C). Rectilinear:
    ρ = tan α.
    """
    _check_view(fov, projection)
    scale = _plane_scale(fov, projection) / (width / 2.0)
    a = (np.asarray(px, dtype=float) - width / 2.0) * scale
    b = (height / 2.0 - np.asarray(py, dtype=float)) * scale
    rho2 = a * a + b * b
    if projection == "stereographic":
        d = np.stack([2.0 * a, 2.0 * b, 1.0 - rho2], axis=-1) / (1.0 + rho2)[..., None]
    else:
        d = np.stack([a, b, np.ones_like(a)], axis=-1) / np.sqrt(1.0 + rho2)[..., None]
    return d


def direction_to_pixel(d, width: int, height: int, fov: float, projection: str = "stereographic"):
    """Inverse of pixel_to_direction: continuous pixel coordinates (px, py) and a visibility mask.

    Directions behind a rectilinear camera (z ≤ 0) or at the stereographic antipode are not visible.
    """
    _check_view(fov, projection)
    d = np.asarray(d, dtype=float)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        denominator = 1.0 + z if projection == "stereographic" else z
        visible = denominator > 1e-12
        safe = np.where(visible, denominator, 1.0)
        a, b = x / safe, y / safe
    scale = _plane_scale(fov, projection) / (width / 2.0)
    px = width / 2.0 + a / scale
    py = height / 2.0 - b / scale
    return px, py, visible
