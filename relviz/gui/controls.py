"""One small control per scene field, built from its FieldSpec (relviz.scene.FIELDS).

Each control does two things only: widget → model (through SceneModel.set) and model → widget
(on ``changed``). A refused value leaves the scene as it was and shows the SceneError under the
control, in red; the next accepted value or outside change clears it. Three kinds cover every
field: a check box for booleans, a drop-down list for choices, a text field for numbers (with a
slider beside it when the field's range is finite). A control may carry ``resets``: fields set in
the same batch (e.g. a new trajectory parameter puts τ back to 0, where it is defined).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QLocale, Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QSlider,
    QVBoxLayout,
    QWidget,
)

from relviz.gui.i18n import number, refusal_text, translate
from relviz.gui.model import SceneModel
from relviz.scene import FIELDS, FieldSpec, SceneError

SLIDER_STEPS = 1000
_UNIT_SYMBOLS = {"deg": "°"}
FIELD_LABELS = {  # the name in words of each field a control edits (every one but the title)
    "spacetime.mass": QT_TRANSLATE_NOOP("Field", "mass"),
    "spacetime.extension": QT_TRANSLATE_NOOP("Field", "extension"),
    "spacetime.white_hole_temperature": QT_TRANSLATE_NOOP("Field", "white hole temperature"),
    "observer.motion": QT_TRANSLATE_NOOP("Field", "motion"),
    "observer.r": QT_TRANSLATE_NOOP("Field", "r"),
    "observer.tau": QT_TRANSLATE_NOOP("Field", "tau"),
    "observer.r0": QT_TRANSLATE_NOOP("Field", "r0"),
    "observer.r_periastron": QT_TRANSLATE_NOOP("Field", "r periastron"),
    "observer.v_infinity": QT_TRANSLATE_NOOP("Field", "v infinity"),
    "observer.energy": QT_TRANSLATE_NOOP("Field", "energy"),
    "observer.angular_momentum": QT_TRANSLATE_NOOP("Field", "angular momentum"),
    "observer.direction": QT_TRANSLATE_NOOP("Field", "direction"),
    "observer.speed": QT_TRANSLATE_NOOP("Field", "speed"),
    "observer.longitude": QT_TRANSLATE_NOOP("Field", "longitude"),
    "observer.latitude": QT_TRANSLATE_NOOP("Field", "latitude"),
    "observer.heading": QT_TRANSLATE_NOOP("Field", "heading"),
    "camera.look": QT_TRANSLATE_NOOP("Field", "look"),
    "camera.yaw": QT_TRANSLATE_NOOP("Field", "yaw"),
    "camera.pitch": QT_TRANSLATE_NOOP("Field", "pitch"),
    "camera.roll": QT_TRANSLATE_NOOP("Field", "roll"),
    "camera.fov": QT_TRANSLATE_NOOP("Field", "fov"),
    "camera.projection": QT_TRANSLATE_NOOP("Field", "projection"),
    "effects.aberration": QT_TRANSLATE_NOOP("Field", "aberration"),
    "effects.doppler": QT_TRANSLATE_NOOP("Field", "doppler"),
    "effects.intensity": QT_TRANSLATE_NOOP("Field", "intensity"),
    "effects.lensing": QT_TRANSLATE_NOOP("Field", "lensing"),
    "effects.gravitational_shift": QT_TRANSLATE_NOOP("Field", "gravitational shift"),
    "effects.amplification": QT_TRANSLATE_NOOP("Field", "amplification"),
    "sky.background": QT_TRANSLATE_NOOP("Field", "background"),
    "sky.stars": QT_TRANSLATE_NOOP("Field", "stars"),
    "sky.star_magnitude_limit": QT_TRANSLATE_NOOP("Field", "star magnitude limit"),
    "sky.temperature": QT_TRANSLATE_NOOP("Field", "temperature"),
    "render.exposure": QT_TRANSLATE_NOOP("Field", "exposure"),
    "render.amplification_map": QT_TRANSLATE_NOOP("Field", "amplification map"),
    "render.supersample": QT_TRANSLATE_NOOP("Field", "supersample"),
}
FIELD_DOCS = {  # each control's tooltip: the field's doc (relviz.scene.FIELDS, a test holds them equal)
    "spacetime.mass": QT_TRANSLATE_NOOP("FieldDoc", "mass M of the hole; 0 is flat spacetime"),
    "spacetime.extension": QT_TRANSLATE_NOOP(
        "FieldDoc", "collapse: past-horizon rays are black (the star that collapsed); maximal: the full analytic "
                    "extension, with region III's own sky and a glowing white hole"),
    "spacetime.white_hole_temperature": QT_TRANSLATE_NOOP(
        "FieldDoc", "black-body temperature of the white hole (maximal extension)"),
    "observer.motion": QT_TRANSLATE_NOOP(
        "FieldDoc", "trajectory: at rest; radial fall from rest at infinity; radial fall from rest at r0; circular "
                    "orbit; E = 1 orbit of periastron r_periastron; orbit of speed v_infinity at infinity and "
                    "periastron r_periastron; geodesic of energy and angular_momentum through r; uniform motion at "
                    "speed in flat spacetime"),
    "observer.r": QT_TRANSLATE_NOOP("FieldDoc", "Schwarzschild radius r at τ = 0 (static, free-fall, circular, geodesic)"),
    "observer.tau": QT_TRANSLATE_NOOP("FieldDoc", "proper time along the trajectory, from its τ = 0 event"),
    "observer.r0": QT_TRANSLATE_NOOP("FieldDoc", "radius of rest where free-fall-from starts"),
    "observer.r_periastron": QT_TRANSLATE_NOOP("FieldDoc", "periastron of the parabolic and hyperbolic orbits"),
    "observer.v_infinity": QT_TRANSLATE_NOOP("FieldDoc", "speed at infinity of the hyperbolic orbit"),
    "observer.energy": QT_TRANSLATE_NOOP("FieldDoc", "energy per unit mass E of the geodesic"),
    "observer.angular_momentum": QT_TRANSLATE_NOOP("FieldDoc", "angular momentum per unit mass L of the geodesic"),
    "observer.direction": QT_TRANSLATE_NOOP("FieldDoc", "whether the geodesic moves inward or outward at r"),
    "observer.speed": QT_TRANSLATE_NOOP("FieldDoc", "speed of the uniform motion"),
    "observer.longitude": QT_TRANSLATE_NOOP("FieldDoc", "sky longitude of the outward radial direction e_r at τ = 0"),
    "observer.latitude": QT_TRANSLATE_NOOP("FieldDoc", "sky latitude of the outward radial direction e_r at τ = 0"),
    "observer.heading": QT_TRANSLATE_NOOP(
        "FieldDoc", "direction of e_t (the motion, the orbital plane) on the sky at e_r: 0 = toward increasing "
                    "longitude, 90 = toward the north pole"),
    "camera.look": QT_TRANSLATE_NOOP(
        "FieldDoc", "named view: at the hole (-e_r), away from it, along the motion, against it, or sideways to it "
                    "(up is the orbit normal e_n)"),
    "camera.yaw": QT_TRANSLATE_NOOP("FieldDoc", "turns the view right about the camera's up axis"),
    "camera.pitch": QT_TRANSLATE_NOOP("FieldDoc", "tilts the view up about its right axis, after the yaw"),
    "camera.roll": QT_TRANSLATE_NOOP("FieldDoc", "turns the camera clockwise about the view axis, last"),
    "camera.fov": QT_TRANSLATE_NOOP("FieldDoc", "full horizontal opening angle (its upper bound depends on projection)"),
    "camera.projection": QT_TRANSLATE_NOOP(
        "FieldDoc", "stereographic keeps the silhouette a circle; rectilinear is the perspective view"),
    "effects.aberration": QT_TRANSLATE_NOOP("FieldDoc", "off: view directions are the reference frame's"),
    "effects.doppler": QT_TRANSLATE_NOOP("FieldDoc", "off: the kinetic part of the frequency shift is 1"),
    "effects.intensity": QT_TRANSLATE_NOOP(
        "FieldDoc", "on: bolometric intensity scales as (1 + z)^-4; off: only the colour shifts"),
    "effects.lensing": QT_TRANSLATE_NOOP("FieldDoc", "off: light travels in straight lines and no silhouette is drawn"),
    "effects.gravitational_shift": QT_TRANSLATE_NOOP("FieldDoc", "off: the gravitational part of the frequency shift is 1"),
    "effects.amplification": QT_TRANSLATE_NOOP("FieldDoc", "stars' flux scales by the solid-angle ratio f of each image"),
    "sky.background": QT_TRANSLATE_NOOP(
        "FieldDoc", "the paper's 5° checkerboard, the Milky Way panorama, a uniform black body, or black"),
    "sky.stars": QT_TRANSLATE_NOOP("FieldDoc", "draw the catalogue stars as point sources"),
    "sky.star_magnitude_limit": QT_TRANSLATE_NOOP("FieldDoc", "faintest V magnitude of the stars drawn"),
    "sky.temperature": QT_TRANSLATE_NOOP("FieldDoc", "black-body temperature of the uniform sky and the checkerboard"),
    "render.exposure": QT_TRANSLATE_NOOP("FieldDoc", "brightness multiplier before tone mapping"),
    "render.amplification_map": QT_TRANSLATE_NOOP("FieldDoc", "multiply the sky by the amplification f (paper Fig. 8)"),
    "render.supersample": QT_TRANSLATE_NOOP("FieldDoc", "samples per pixel along each axis"),
}
CHOICE_NAMES = {  # the drop-downs' words for the choice values (the scene keeps the value)
    "collapse": QT_TRANSLATE_NOOP("Choice", "collapse"),
    "maximal": QT_TRANSLATE_NOOP("Choice", "maximal"),
    "static": QT_TRANSLATE_NOOP("Choice", "static"),
    "free-fall": QT_TRANSLATE_NOOP("Choice", "free-fall"),
    "free-fall-from": QT_TRANSLATE_NOOP("Choice", "free-fall-from"),
    "circular": QT_TRANSLATE_NOOP("Choice", "circular"),
    "parabolic": QT_TRANSLATE_NOOP("Choice", "parabolic"),
    "hyperbolic": QT_TRANSLATE_NOOP("Choice", "hyperbolic"),
    "geodesic": QT_TRANSLATE_NOOP("Choice", "geodesic"),
    "uniform": QT_TRANSLATE_NOOP("Choice", "uniform"),
    "in": QT_TRANSLATE_NOOP("Choice", "in"),
    "out": QT_TRANSLATE_NOOP("Choice", "out"),
    "hole": QT_TRANSLATE_NOOP("Choice", "hole"),
    "away": QT_TRANSLATE_NOOP("Choice", "away"),
    "forward": QT_TRANSLATE_NOOP("Choice", "forward"),
    "backward": QT_TRANSLATE_NOOP("Choice", "backward"),
    "left": QT_TRANSLATE_NOOP("Choice", "left"),
    "right": QT_TRANSLATE_NOOP("Choice", "right"),
    "up": QT_TRANSLATE_NOOP("Choice", "up"),
    "down": QT_TRANSLATE_NOOP("Choice", "down"),
    "stereographic": QT_TRANSLATE_NOOP("Choice", "stereographic"),
    "rectilinear": QT_TRANSLATE_NOOP("Choice", "rectilinear"),
    "checkerboard": QT_TRANSLATE_NOOP("Choice", "checkerboard"),
    "milky-way": QT_TRANSLATE_NOOP("Choice", "milky-way"),
    "none": QT_TRANSLATE_NOOP("Choice", "none"),
}
ALLOWED_WORDS = (QT_TRANSLATE_NOOP("FieldSpec", "true, false"), QT_TRANSLATE_NOOP("FieldSpec", "any text"),
                 QT_TRANSLATE_NOOP("FieldSpec", "any finite number"))  # FieldSpec.allowed()'s words


def field_label(spec: FieldSpec) -> str:
    """The field's name in words (FIELD_LABELS, in the window's language), with its unit:
    "star magnitude limit (mag)", "r (M)"."""
    name = translate("Field", FIELD_LABELS[spec.key])
    unit = _UNIT_SYMBOLS.get(spec.unit, spec.unit)
    return f"{name} ({unit})" if unit else name


def choice_name(value: str) -> str:
    """A choice value in the window's words ("milky-way" → "Voie lactée" in French)."""
    return translate("Choice", CHOICE_NAMES[value])


def field_tooltip(spec: FieldSpec) -> str:
    """The key (as a scene file writes it), what the field means and the values it takes."""
    allowed = ", ".join(map(choice_name, spec.choices)) if spec.choices else translate("FieldSpec", spec.allowed())
    return translate("FieldControl", "{key}: {doc} (allowed: {allowed})").format(
        key=spec.key, doc=translate("FieldDoc", FIELD_DOCS[spec.key]), allowed=allowed)


def typed_number(text: str) -> str:
    """A number as typed in the window's language, as the scene reads it: "12,5" in French is 12.5
    (a point is read too: a value pasted from a scene file)."""
    point = QLocale().decimalPoint()
    return text.replace(point, ".") if point != "." else text


def format_value(value: Any) -> str:
    """A number as the text fields show it: short, exact where it is short, with the window's
    decimal sign ("12,5" in French)."""
    return number(value, ".6g") if isinstance(value, float) else str(value)


class FieldControl(QWidget):
    """Base of the controls: the editor widget on top, the refusal message under it."""

    def __init__(self, model: SceneModel, key: str, resets: Mapping[str, Any] | None = None,
                 parent: QWidget | None = None):
        super().__init__(parent)
        self.model = model
        self.key = key
        self.spec = FIELDS[key]
        self.resets = dict(resets or {})
        self.error_label = QLabel()
        self.error_label.setObjectName("fieldError")
        self.error_label.setTextFormat(Qt.TextFormat.PlainText)  # the refusal quotes the value given
        self.error_label.setWordWrap(True)
        self.error_label.hide()
        self.editor_row = QHBoxLayout()
        self.editor_row.setContentsMargins(0, 0, 0, 0)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(2)
        layout.addLayout(self.editor_row)
        layout.addWidget(self.error_label)
        self.setToolTip(field_tooltip(self.spec))
        model.changed.connect(self._on_model_changed)

    def describe(self, editor: QWidget, named: bool = True) -> None:
        """The editor's tooltip and, for a screen reader, its accessible name (the field's label,
        unless ``named`` is False: a check box is named by its text) and description (the tooltip)."""
        editor.setToolTip(self.toolTip())
        editor.setAccessibleDescription(self.toolTip())
        if named:
            editor.setAccessibleName(field_label(self.spec))

    def submit(self, value: Any) -> bool:
        """Ask the model for the value; on refusal show why and put the model's value back."""
        try:
            self.model.update({self.key: value, **self.resets})
        except SceneError as error:
            self.show_error(refusal_text(error))
            self.show_value(self.model.get(self.key))
            return False
        self.clear_error()
        return True

    def show_error(self, message: str) -> None:
        self.error_label.setText(message)
        self.error_label.show()

    def clear_error(self) -> None:
        self.error_label.hide()

    def show_value(self, value: Any) -> None:
        raise NotImplementedError

    def _on_model_changed(self, keys) -> None:
        if self.key in keys:
            self.clear_error()
            self.show_value(self.model.get(self.key))


class BoolControl(FieldControl):
    """A check box; ``text`` replaces the field's name as its label."""

    def __init__(self, model: SceneModel, key: str, text: str | None = None, resets=None, parent=None):
        super().__init__(model, key, resets, parent)
        self.check_box = QCheckBox(text or field_label(self.spec))
        self.describe(self.check_box, named=False)
        self.editor_row.addWidget(self.check_box)
        self.show_value(model.get(key))
        self.check_box.toggled.connect(self.submit)

    def show_value(self, value: bool) -> None:
        self.check_box.blockSignals(True)
        self.check_box.setChecked(bool(value))
        self.check_box.blockSignals(False)


class ChoiceControl(FieldControl):
    """A drop-down list of the field's choices."""

    def __init__(self, model: SceneModel, key: str, resets=None, parent=None):
        super().__init__(model, key, resets, parent)
        self.combo = QComboBox()
        for value in self.spec.choices:
            self.combo.addItem(choice_name(value), value)  # shown in words, the value as its data
        self.describe(self.combo)
        self.editor_row.addWidget(self.combo)
        self.show_value(model.get(key))
        self.combo.activated.connect(lambda index: self.submit(self.combo.itemData(index)))

    def show_value(self, value: str) -> None:
        self.combo.blockSignals(True)
        self.combo.setCurrentIndex(self.combo.findData(value))
        self.combo.blockSignals(False)


class NumberControl(FieldControl):
    """A text field (Enter or leaving it submits), and a slider when both ends are finite."""

    def __init__(self, model: SceneModel, key: str, resets=None, parent=None):
        super().__init__(model, key, resets, parent)
        self.line_edit = QLineEdit()
        self.line_edit.setMaximumWidth(110)
        self.describe(self.line_edit)
        self.editor_row.addWidget(self.line_edit)
        self.slider = None
        if self.spec.low is not None and self.spec.high is not None:
            self.slider = QSlider(Qt.Orientation.Horizontal)
            self.slider.setRange(0, self._slider_steps())
            self.slider.setMinimumWidth(80)
            self.describe(self.slider)
            self.editor_row.addWidget(self.slider, stretch=1)
            self.slider.valueChanged.connect(lambda position: self.submit(self._slider_value(position)))
        self.show_value(model.get(key))
        self.line_edit.editingFinished.connect(self._submit_text)

    def _submit_text(self) -> None:
        typed = self.line_edit.text()
        if typed != format_value(self.model.get(self.key)) and not self.submit(typed_number(typed)):
            self.line_edit.setText(typed)  # keep what was typed, as typed ("1,5" in French), to correct it
            self.line_edit.setProperty("refused", True)
            self.line_edit.style().polish(self.line_edit)

    def clear_error(self) -> None:
        super().clear_error()
        if self.line_edit.property("refused"):
            self.line_edit.setProperty("refused", False)
            self.line_edit.style().polish(self.line_edit)

    def _slider_steps(self) -> int:
        return int(self.spec.high - self.spec.low) if self.spec.type is int else SLIDER_STEPS

    def _slider_value(self, position: int) -> float | int:
        """The value at a slider position; an open end of the range is approached by half a step."""
        steps = self._slider_steps()
        low, high = self.spec.low, self.spec.high
        if self.spec.type is int:
            return int(low) + position
        fraction = position / steps
        if position == 0 and self.spec.low_open:
            fraction = 0.5 / steps
        if position == steps and self.spec.high_open:
            fraction = 1.0 - 0.5 / steps
        return low + (high - low) * fraction

    def show_value(self, value: float | int) -> None:
        self.line_edit.setText(format_value(value))
        if self.slider is not None:
            position = (value - self.spec.low) / (self.spec.high - self.spec.low) * self._slider_steps()
            self.slider.blockSignals(True)
            self.slider.setValue(int(round(position)) if math.isfinite(position) else 0)
            self.slider.blockSignals(False)


def field_control(model: SceneModel, key: str, resets: Mapping[str, Any] | None = None) -> FieldControl:
    """The control for a field's type: check box, drop-down list or number field."""
    spec = FIELDS[key]
    if spec.type is bool:
        return BoolControl(model, key, resets=resets)
    if spec.choices:
        return ChoiceControl(model, key, resets=resets)
    if spec.type in (int, float):
        return NumberControl(model, key, resets=resets)
    raise TypeError(f"{key}: no control for a {spec.type.__name__} field")


class FieldGroup(QGroupBox):
    """A titled form of field controls; ``controls`` maps each key to its control."""

    def __init__(self, title: str, model: SceneModel, keys, resets: Mapping[str, Any] | None = None,
                 parent=None):
        super().__init__(title, parent)
        self.form = QFormLayout(self)
        self.form.setFieldGrowthPolicy(QFormLayout.FieldGrowthPolicy.AllNonFixedFieldsGrow)
        self.form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
        self.controls: dict[str, FieldControl] = {}
        for key in keys:
            control = field_control(model, key, resets)
            self.controls[key] = control
            if isinstance(control, BoolControl):
                self.form.addRow(control)
            else:
                self.form.addRow(field_label(control.spec), control)

    def set_visible_keys(self, keys) -> None:
        """Show the rows of these keys only."""
        for key, control in self.controls.items():
            self.form.setRowVisible(control, key in keys)
