"""Plots kept in step with the view (pyqtgraph): the deflection function φ∞(ψ) with the ray under
the cursor (paper Fig. 1), the effective potential with the observer's r and E², and the orbit seen
from above with the horizon and the photon sphere. Units of M; angles in degrees."""

from __future__ import annotations

import functools
import math

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt
from PySide6.QtGui import QBrush, QColor, QPen
from PySide6.QtWidgets import QGraphicsEllipseItem, QTabWidget

from relviz.gui.i18n import number, translate, with_decimal_sign
from relviz.gui.model import SceneModel
from relviz.gui.player import tau_span
from relviz.gui.readout import RayReadout
from relviz.physics.orbits import effective_potential
from relviz.physics.rays import OTHER_SKY, SKY
from relviz.physics.spacetime import HORIZON_RADIUS, PHOTON_SPHERE_RADIUS
from relviz.scene import Scene

pg.setConfigOptions(antialias=True, background="#16181d", foreground="#d8dbe2")

TRACK_SAMPLES = 600
PHI_RANGE_DEG = 900.0  # up to 5π, as the paper's Fig. 1
OUR_SKY_PEN = pg.mkPen("#6cb6ff", width=2)
OTHER_SKY_PEN = pg.mkPen("#f0a35e", width=2)
REFERENCE_PEN = pg.mkPen("#8a8f99", width=1, style=Qt.PenStyle.DashLine)
MARK_PEN = pg.mkPen("#ffd24a", width=1.5)
MARK_BRUSH = pg.mkBrush("#ffd24a")
HOLE_AXIS_LABEL = QT_TRANSLATE_NOOP("DeflectionPlot", "look angle ψ (°), 180 = at the hole")


@functools.lru_cache(maxsize=8)
def _track(trajectory, span: tuple[float, float]) -> dict[str, np.ndarray]:
    return trajectory.sample(np.linspace(span[0], span[1], TRACK_SAMPLES))


def orbit_track(scene: Scene) -> dict[str, np.ndarray] | None:
    """The observer's trajectory sampled over the time slider's range (cached), or None."""
    span = tau_span(scene)
    return None if span is None else _track(scene.trajectory(), span)


class LocaleAxis(pg.AxisItem):
    """An axis whose tick labels have the window's decimal sign (0,8 in French)."""

    def tickStrings(self, values, scale, spacing):
        return [with_decimal_sign(text) for text in super().tickStrings(values, scale, spacing)]


def locale_axes() -> dict[str, LocaleAxis]:
    """The bottom and left axes of a plot, with the window's decimal sign."""
    return {side: LocaleAxis(side) for side in ("bottom", "left")}


def _mark() -> pg.ScatterPlotItem:
    return pg.ScatterPlotItem(size=11, pen=pg.mkPen("#16181d", width=1.5), brush=MARK_BRUSH)


def deflection_title(view) -> str:
    """What the deflection plot shows for this view, in words that are true of its spacetime."""
    if view.observer.flat:
        return translate("DeflectionPlot", "Flat spacetime: φ∞ = ψ")
    if view.table is None:
        return translate("DeflectionPlot", "Light bending off: φ∞ = ψ")
    return translate("DeflectionPlot", "Deflection at r = {r} M").format(r=number(view.observer.r, ".4g"))  # Fig. 1


class DeflectionPlot(pg.PlotWidget):
    """φ∞ against the look angle ψ of the reference observer at the observer's r (paper Fig. 1)."""

    def __init__(self, model: SceneModel, parent=None):
        super().__init__(parent, axisItems=locale_axes())
        self.model = model
        self._shown = None  # the (table, extension) drawn
        self._legend_origins = None  # the branches the legend names
        item = self.getPlotItem()
        item.setLabel("bottom", translate("DeflectionPlot", HOLE_AXIS_LABEL))
        item.setLabel("left", self.tr("sky azimuth φ∞ (°)"))
        item.showGrid(x=True, y=True, alpha=0.25)
        item.getAxis("left").setTicks([[(k * 180.0, f"{k * 180}") for k in range(6)]])
        item.getAxis("bottom").setTicks([[(a, f"{a}") for a in range(0, 181, 30)]])
        self.legend = item.addLegend(offset=(10, 10))
        self.straight = item.plot([0.0, 180.0], [0.0, 180.0], pen=REFERENCE_PEN, name=self.tr("straight rays: φ∞ = ψ"))
        self.curves = {SKY: item.plot(pen=OUR_SKY_PEN, name=self.tr("from our sky")),
                       OTHER_SKY: item.plot(pen=OTHER_SKY_PEN, name=self.tr("from the other universe"))}
        self.edges = [pg.InfiniteLine(angle=90, pen=REFERENCE_PEN) for _ in range(2)]
        self.cursor_line = pg.InfiniteLine(angle=90, pen=MARK_PEN)
        self.cursor_point = _mark()
        for decoration in (*self.edges, self.cursor_line, self.cursor_point):
            item.addItem(decoration)
        self.cursor_line.hide()
        item.setRange(xRange=(0.0, 180.0), yRange=(0.0, PHI_RANGE_DEG), padding=0.02)
        model.changed.connect(self.refresh)
        self.refresh()

    def refresh(self, _keys=()) -> None:
        view = self.model.view
        table = view.table
        self.setTitle(deflection_title(view))
        self.getPlotItem().setLabel("bottom", self.tr("look angle ψ (°)") if view.observer.flat
                                    else translate("DeflectionPlot", HOLE_AXIS_LABEL))
        extension = view.scene.spacetime.extension
        if table is not None and self._shown is not None and table is self._shown[0] and extension == self._shown[1]:
            # (by identity: tables hold arrays, and an equal table rebuilt for the same r cannot be compared with ==)
            return
        self._shown = (table, extension)
        drawn = [branch for branch in (table.branches if table is not None else ())
                 if branch.origin == SKY or extension == "maximal"]  # a collapse has no region III
        origins = [branch.origin for branch in drawn]
        if origins != self._legend_origins:  # rebuilt only when it changes (it costs 3 ms a frame)
            self._legend_origins = origins
            self.legend.clear()
            self.legend.addItem(self.straight, self.straight.name())
            for origin, curve in self.curves.items():
                if origin in origins:
                    self.legend.addItem(curve, curve.name())
        for origin, curve in self.curves.items():
            branch = next((b for b in drawn if b.origin == origin), None)
            if branch is None:
                curve.setData([], [])
            else:
                curve.setData(np.degrees(branch.psi_of_x(branch.x)), np.degrees(branch.phi))
        for index, line in enumerate(self.edges):
            line.setVisible(index < len(drawn))
            if index < len(drawn):
                line.setValue(math.degrees(drawn[index].edge))

    def mark_ray(self, readout: RayReadout) -> None:
        """Mark the ray under the cursor: its look angle, and its φ∞ where it comes from a sky."""
        self.cursor_line.setValue(readout.look_angle_deg)
        self.cursor_line.show()
        if math.isfinite(readout.phi_inf_deg):
            self.cursor_point.setData([readout.look_angle_deg], [readout.phi_inf_deg])
        else:
            self.cursor_point.setData([], [])


class PotentialPlot(pg.PlotWidget):
    """V(r) = A (1 + L²/r²) for the observer's L, with its r and its E² = u_t² marked."""

    def __init__(self, model: SceneModel, parent=None):
        super().__init__(parent, axisItems=locale_axes())
        self.model = model
        item = self.getPlotItem()
        item.setLabel("bottom", "r (M)")
        item.setLabel("left", "A (1 + L²/r²)")
        item.showGrid(x=True, y=True, alpha=0.25)
        self.curve = item.plot(pen=OUR_SKY_PEN)
        self.energy_line = pg.InfiniteLine(angle=0, pen=MARK_PEN, label="E²", labelOpts={"position": 0.95})
        self.radius_line = pg.InfiniteLine(angle=90, pen=REFERENCE_PEN)
        self.point = _mark()
        for decoration in (self.energy_line, self.radius_line, self.point):
            item.addItem(decoration)
        self._curve_key = None
        model.changed.connect(self.refresh)
        self.refresh()

    def refresh(self, _keys=()) -> None:
        view = self.model.view
        observer, state = view.observer, view.state
        angular_momentum = state.L if state is not None else 0.0
        energy_squared = state.ut_cov ** 2 if state is not None else 1.0
        mass = 0.0 if observer.flat else 1.0
        track = orbit_track(self.model.scene)
        key = (angular_momentum, energy_squared, mass, id(track), observer.r if track is None else None)
        if key != self._curve_key:  # a new orbit: a new curve and range (none while it is followed)
            self._curve_key = key
            self._draw_curve(angular_momentum, energy_squared, mass, track, observer.r)
        self.radius_line.setValue(observer.r)
        self.point.setData([observer.r], [float(effective_potential(observer.r, angular_momentum, mass))])

    def _draw_curve(self, angular_momentum, energy_squared, mass, track, r_now) -> None:
        radii_seen = track["r"] if track is not None else np.array([r_now])
        r_max = min(max(25.0, 1.3 * float(np.max(radii_seen))), 1e4)
        radii = np.linspace(1.0 if mass else 0.2, r_max, 800)
        self.curve.setData(radii, effective_potential(radii, angular_momentum, mass))
        self.energy_line.setValue(energy_squared)
        along = effective_potential(radii_seen, angular_momentum, mass)
        top = max(1.2, 1.15 * energy_squared, 1.1 * float(np.max(along)))
        bottom = min(0.0, float(np.min(along)) - 0.1 * top)
        self.getPlotItem().setRange(xRange=(0.0, r_max), yRange=(bottom, top), padding=0.02)
        self.setTitle(self.tr("Effective potential, L = {L} M, E² = {energy_squared}").format(
            L=number(angular_momentum, ".4g"), energy_squared=number(energy_squared, ".4g")))


class OrbitPlot(pg.PlotWidget):
    """The orbit in its plane, seen from above: the track over the slider's range, the observer,
    the horizon (black disc) and the photon sphere (dashed)."""

    def __init__(self, model: SceneModel, parent=None):
        super().__init__(parent, axisItems=locale_axes())
        self.model = model
        item = self.getPlotItem()
        item.setAspectLocked(True)
        item.setLabel("bottom", "x (M)")
        item.setLabel("left", "y (M)")
        item.showGrid(x=True, y=True, alpha=0.2)
        self.horizon = QGraphicsEllipseItem(-HORIZON_RADIUS, -HORIZON_RADIUS, 2 * HORIZON_RADIUS,
                                            2 * HORIZON_RADIUS)
        self.horizon.setBrush(QBrush(QColor("black")))
        self.horizon.setPen(QPen(QColor("#8a8f99"), 0))
        item.addItem(self.horizon)
        angles = np.linspace(0.0, 2.0 * np.pi, 200)
        self.photon_sphere = item.plot(PHOTON_SPHERE_RADIUS * np.cos(angles),
                                       PHOTON_SPHERE_RADIUS * np.sin(angles), pen=REFERENCE_PEN)
        self.track = item.plot(pen=OUR_SKY_PEN)
        self.observer = _mark()
        item.addItem(self.observer)
        self._track = None
        model.changed.connect(self.refresh)
        self.refresh()

    def refresh(self, _keys=()) -> None:
        view = self.model.view
        flat = view.observer.flat
        self.horizon.setVisible(not flat)
        self.photon_sphere.setVisible(not flat)
        phi = view.state.phi if view.state is not None else 0.0
        r = view.observer.r
        self.observer.setData([r * math.cos(phi)], [r * math.sin(phi)])
        region = view.state.region if view.state is not None else "I"
        self.setTitle(self.tr("Flat spacetime: no hole to orbit") if flat
                      else self.tr("Orbit seen from above (region {region} now)").format(region=region))
        track = orbit_track(self.model.scene)
        if track is self._track:
            return
        self._track = track
        if track is None:
            self.track.setData([], [])
            extent = max(4.0, 1.2 * r)
        else:
            self.track.setData(track["r"] * np.cos(track["phi"]), track["r"] * np.sin(track["phi"]))
            extent = max(4.0, 1.1 * float(np.max(track["r"])))
        self.getPlotItem().setRange(xRange=(-extent, extent), yRange=(-extent, extent), padding=0.02)


class PlotsPanel(QTabWidget):
    """The three plots as tabs; in flat spacetime only the deflection (φ∞ = ψ): there is no
    potential well and no hole to orbit."""

    def __init__(self, model: SceneModel, parent=None):
        super().__init__(parent)
        self.model = model
        self.deflection = DeflectionPlot(model)
        self.potential = PotentialPlot(model)
        self.orbit = OrbitPlot(model)
        self.addTab(self.deflection, self.tr("Deflection φ∞(ψ)"))
        self.addTab(self.potential, self.tr("Potential"))
        self.addTab(self.orbit, self.tr("Orbit"))
        model.changed.connect(self.refresh)
        self.refresh()

    def refresh(self, _keys=()) -> None:
        curved = not self.model.view.observer.flat
        for plot in (self.potential, self.orbit):
            self.setTabVisible(self.indexOf(plot), curved)
