"""From a Scene to the geometry of one view: the observer, its axes on the sky, the camera, the table.

Sky coordinates are Cartesian on the celestial sphere of the background: x toward longitude 0 on the
equator, z toward the north pole (for the Milky Way and the stars, longitude = RA and latitude = Dec,
J2000). The observer's local axes (e_r, e_t, e_n) are placed on that sphere by the scene: e_r at
(longitude, latitude) at τ = 0, e_t along `heading`, and both turned by the orbital azimuth φ(τ) in
their plane; e_n is the orbit normal.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from relviz.physics.camera import look_basis
from relviz.physics.optics import LocalObserver
from relviz.physics.orbits import ObserverState
from relviz.physics.table import DeflectionTable
from relviz.scene import Scene
from relviz.scene.model import deflection_table


def sky_unit_vector(longitude_deg, latitude_deg) -> np.ndarray:
    """Unit vector on the sky at (longitude, latitude) in degrees."""
    lon, lat = np.radians(longitude_deg), np.radians(latitude_deg)
    return np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], axis=-1)


def local_to_sky(longitude: float, latitude: float, heading: float, orbital_phase: float = 0.0) -> np.ndarray:
    """3×3 matrix whose columns are e_r, e_t, e_n on the sky.

    `heading` (deg) is the direction of e_t at τ = 0: 0 toward increasing longitude, 90 toward the
    north pole (at a pole, longitude 0 plays east's role); `orbital_phase` (rad) turns e_r toward e_t.
    """
    e_r = sky_unit_vector(longitude, latitude)
    lon = np.radians(longitude)
    east = np.array([-np.sin(lon), np.cos(lon), 0.0])
    north = np.cross(e_r, east)
    h = np.radians(heading)
    e_t = np.cos(h) * east + np.sin(h) * north
    r_now = np.cos(orbital_phase) * e_r + np.sin(orbital_phase) * e_t
    t_now = -np.sin(orbital_phase) * e_r + np.cos(orbital_phase) * e_t
    return np.column_stack([r_now, t_now, np.cross(r_now, t_now)])


@dataclass(frozen=True)
class View:
    """Everything a renderer needs about where the observer is, how it moves and where it looks."""

    scene: Scene
    state: ObserverState | None  # None for a static observer in flat space
    observer: LocalObserver
    to_sky: np.ndarray  # local axes → sky (columns e_r, e_t, e_n)
    camera_basis: np.ndarray  # columns: the camera's right, up, forward in local axes (camera → local)
    motion: np.ndarray  # unit direction of motion in local axes (for the named looks)

    @classmethod
    def from_scene(cls, scene: Scene) -> "View":
        trajectory = scene.trajectory()
        flat = scene.spacetime.mass == 0
        if trajectory is None:
            state, velocity, gamma, r, phase = None, np.zeros(3), 1.0, scene.observer.r, 0.0
        else:
            state = trajectory.state(scene.observer.tau)  # the scene checked τ against the orbit
            velocity, r, phase = state.velocity_in_reference_frame(), state.r, state.phi
            gamma = state.gamma_relative_to_reference()  # 1 − |v| from r, not from v's rounding
        observer = LocalObserver(r=r, velocity=velocity, mass=0.0 if flat else 1.0, gamma=gamma)
        o = scene.observer
        to_sky = local_to_sky(o.longitude, o.latitude, o.heading, phase)
        motion = _motion_direction(observer, state)
        c = scene.camera
        basis = look_basis(c.look, motion=motion, yaw=c.yaw, pitch=c.pitch, roll=c.roll)
        return cls(scene=scene, state=state, observer=observer, to_sky=to_sky, camera_basis=basis, motion=motion)

    @property
    def table(self) -> DeflectionTable | None:
        """The deflection table for the observer's r (None in flat space or with lensing off)."""
        if self.observer.flat or not self.scene.effects.lensing:
            return None
        return deflection_table(float(self.observer.r))


def _motion_direction(observer: LocalObserver, state: ObserverState | None) -> np.ndarray:
    """The observer's direction of motion relative to the effects frame, in its own axes; at rest
    there: e_t (static) or inward (a radial plunge inside the horizon, at rest in the free-fall frame)."""
    forward = observer.direction_of_motion
    if forward is not None:
        return forward
    if state is not None and state.ur < 0 and state.L == 0:
        return np.array([-1.0, 0.0, 0.0])
    return np.array([0.0, 1.0, 0.0])
