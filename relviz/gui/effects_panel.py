"""The effects panel: the six switches in teaching order, a "next effect" step, and what is seen.

Below the switches: the spacetime (M = 0 is flat), the sky and the display, one control per field.
In flat spacetime the switches of the black hole's effects (light bending, the gravitational shift,
amplification) have nothing to act on: they are greyed out and "next effect" skips them, and the
spacetime shows no extension or white hole. Check boxes draw an outlined box when off and a filled
one with a check mark when on, so that both states read on the dark background (and on a projector),
and not by colour alone.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QSizePolicy, QVBoxLayout, QWidget

from relviz.gui.controls import BoolControl, FieldGroup
from relviz.gui.i18n import translate
from relviz.gui.model import SceneModel
from relviz.scene import EFFECT_ORDER, SceneError

# The effects' names in the window (relviz.render.panel.EFFECT_LABELS, capitalised: the headless
# figures keep theirs in English), and what each does; shown through effect_name / effect_explanation.
EFFECT_NAMES = {
    "aberration": QT_TRANSLATE_NOOP("Effect", "Aberration"),
    "doppler": QT_TRANSLATE_NOOP("Effect", "Doppler shift"),
    "intensity": QT_TRANSLATE_NOOP("Effect", "Intensity"),
    "lensing": QT_TRANSLATE_NOOP("Effect", "Light bending"),
    "gravitational_shift": QT_TRANSLATE_NOOP("Effect", "Gravitational shift"),
    "amplification": QT_TRANSLATE_NOOP("Effect", "Amplification"),
}
EFFECT_EXPLANATIONS = {
    "aberration": QT_TRANSLATE_NOOP("Effect", "Your motion crowds the sky toward where you are going."),
    "doppler": QT_TRANSLATE_NOOP("Effect", "Light ahead of you turns bluer, light behind you redder."),
    "intensity": QT_TRANSLATE_NOOP("Effect", "Beaming: brightness follows the shift as (1 + z)⁻⁴; off, only "
                                             "colours change."),
    "lensing": QT_TRANSLATE_NOOP("Effect", "Light rays bend: the black silhouette, the Einstein ring, ghost images."),
    "gravitational_shift": QT_TRANSLATE_NOOP("Effect", "Light falling toward the hole gains energy and turns bluer."),
    "amplification": QT_TRANSLATE_NOOP("Effect", "Lensing focuses starlight: each star image is brightened by f."),
}
SPACETIME_KEYS = ("spacetime.mass", "spacetime.extension", "spacetime.white_hole_temperature")
SKY_KEYS = ("sky.background", "sky.stars", "sky.star_magnitude_limit", "sky.temperature")
DISPLAY_KEYS = ("render.exposure", "render.amplification_map", "render.supersample")
FLAT_SPACE_INERT = ("lensing", "gravitational_shift", "amplification")  # no hole: nothing to act on
CHECK_MARK = Path(__file__).resolve().parent / "icons" / "check.svg"
CHECK_BOX_STYLE = """
QCheckBox::indicator { width: 18px; height: 18px; border: 2px solid #aeb6c6; border-radius: 3px;
                       background: #1a1c21; }
QCheckBox::indicator:hover { border-color: #ffffff; }
QCheckBox::indicator:checked { background: #3d7bd9; border-color: #9cc2ff; image: url("CHECK_MARK"); }
QCheckBox::indicator:disabled { border-color: #4a4f59; background: #23262d; }
QCheckBox::indicator:checked:disabled { background: #3a4353; }
QCheckBox#effectSwitch::indicator { width: 22px; height: 22px; }
QCheckBox:disabled { color: #6d727c; }
""".replace("CHECK_MARK", CHECK_MARK.as_posix())


def effect_name(name: str) -> str:
    """An effect's name in the window's language ("Light bending")."""
    return translate("Effect", EFFECT_NAMES[name])


def effect_explanation(name: str) -> str:
    """What an effect does, in one line, in the window's language."""
    return translate("Effect", EFFECT_EXPLANATIONS[name])


def spacetime_kind(spacetime) -> str:
    """What the spacetime is now, in words (the line under the spacetime group's title)."""
    if spacetime.mass == 0:
        return translate("EffectsPanel", "Flat, no black hole")
    if spacetime.extension == "maximal":
        return translate("EffectsPanel", "Eternal black hole")
    return translate("EffectsPanel", "Black hole from collapse")


def active_effects(flat: bool) -> tuple[str, ...]:
    """The effects, in teaching order, that can act: in flat spacetime those of the hole cannot."""
    return tuple(name for name in EFFECT_ORDER if not (flat and name in FLAT_SPACE_INERT))


def next_effects(effects, flat: bool = False) -> dict[str, bool]:
    """The switches after one "next effect" step: the first one off in teaching order goes on
    (in flat spacetime skipping those of the hole); when all are on, all go off (the sequence
    starts again)."""
    off = [name for name in active_effects(flat) if not getattr(effects, name)]
    if not off:
        return {f"effects.{name}": False for name in EFFECT_ORDER}
    return {f"effects.{off[0]}": True}


class EffectsPanel(QWidget):
    """"All off" and "Next effect", the switches with one-line explanations, then the scene settings."""

    def __init__(self, model: SceneModel, parent=None):
        super().__init__(parent)
        self.model = model
        layout = QVBoxLayout(self)
        self.all_off_button = QPushButton(self.tr("All off"))
        self.all_off_button.clicked.connect(self.all_off)
        self.next_button = QPushButton()
        self.next_button.setObjectName("primary")
        self.next_button.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Fixed)
        self.next_button.setMinimumWidth(150)  # its text changes: it must not widen the panel
        self.next_button.clicked.connect(self.next_effect)
        layout.addWidget(self.next_button)  # a row of its own: "Suivant : Décalage gravitationnel" is long
        buttons = QHBoxLayout()
        buttons.addWidget(self.all_off_button)
        buttons.addStretch(1)
        layout.addLayout(buttons)
        self.switches: dict[str, BoolControl] = {}
        for number, name in enumerate(EFFECT_ORDER, start=1):
            switch = BoolControl(model, f"effects.{name}", text=f"{number}. {effect_name(name)}")
            switch.check_box.setObjectName("effectSwitch")
            explanation = QLabel(effect_explanation(name))
            explanation.setObjectName("explanation")
            explanation.setWordWrap(True)
            switch.layout().insertWidget(1, explanation)
            self.switches[name] = switch
            layout.addWidget(switch)
        self.spacetime = FieldGroup(self.tr("Spacetime"), model, SPACETIME_KEYS)
        self.spacetime_kind = QLabel()  # under the short title, wrapping: a long title is cut at 1024×768
        self.spacetime_kind.setObjectName("spacetimeKind")
        self.spacetime_kind.setWordWrap(True)
        self.spacetime.form.insertRow(0, self.spacetime_kind)
        self.sky = FieldGroup(self.tr("Sky"), model, SKY_KEYS)
        self.display = FieldGroup(self.tr("Display"), model, DISPLAY_KEYS)
        for group in (self.spacetime, self.sky, self.display):
            layout.addWidget(group)
        layout.addStretch(1)
        self.setStyleSheet(CHECK_BOX_STYLE)
        model.changed.connect(self._on_model_changed)
        self._fit_spacetime()

    @property
    def flat(self) -> bool:
        return self.model.scene.spacetime.mass == 0

    def next_effect(self) -> None:
        self._apply(next_effects(self.model.scene.effects, self.flat))

    def all_off(self) -> None:
        self._apply({f"effects.{name}": False for name in EFFECT_ORDER})

    def _apply(self, changes) -> None:
        try:
            self.model.update(changes)
        except SceneError:
            pass  # announced by the model

    def _on_model_changed(self, keys) -> None:
        if any(key.startswith(("effects.", "spacetime.")) for key in keys):
            self._fit_spacetime()

    def _fit_spacetime(self) -> None:
        """Heading, rows, switches and the next step as the spacetime allows."""
        spacetime = self.model.scene.spacetime
        self.spacetime_kind.setText(spacetime_kind(spacetime))
        shown = {"spacetime.mass"} if self.flat else {"spacetime.mass", "spacetime.extension"}
        if not self.flat and spacetime.extension == "maximal":
            shown.add("spacetime.white_hole_temperature")  # only the eternal hole has a white hole
        self.spacetime.set_visible_keys(shown)
        for name, switch in self.switches.items():
            inert = self.flat and name in FLAT_SPACE_INERT
            switch.setEnabled(not inert)
            switch.check_box.setToolTip(self.tr("No black hole in flat spacetime: nothing for this effect to act on")
                                        if inert else switch.toolTip())
        changes = next_effects(self.model.scene.effects, self.flat)
        if len(changes) > 1:
            self.next_button.setText(self.tr("Start again: all off") + "  ▸")
        else:
            name = next(iter(changes)).partition(".")[2]
            self.next_button.setText(self.tr("Next: {effect}").format(effect=effect_name(name)) + "  ▸")
