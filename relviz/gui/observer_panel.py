"""The observer panel (motion, its parameters, proper time, what the observer measures) and the
camera panel (where the observer looks)."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt
from PySide6.QtWidgets import (
    QComboBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSlider,
    QVBoxLayout,
    QWidget,
)

from relviz.gui.controls import FieldGroup
from relviz.gui.i18n import number, translate
from relviz.gui.model import FAILURES, SceneModel, one_line
from relviz.gui.player import SECONDS_PER_SPAN, Player, tau_span
from relviz.gui.readout import observer_readouts
from relviz.scene import TRAJECTORY_PARAMETERS, SceneError

TIME_STEPS = 1000
SPEEDS = {"¼×": 0.25, "½×": 0.5, "1×": 1.0, "2×": 2.0, "4×": 4.0, "8×": 8.0}
READOUT_NAMES = {"r": "r", "speed": QT_TRANSLATE_NOOP("ObserverPanel", "speed"), "γ": "γ",
                 "region": QT_TRANSLATE_NOOP("ObserverPanel", "region")}  # observer_readouts' rows
PLACEMENT_KEYS = ("observer.longitude", "observer.latitude", "observer.heading")
CAMERA_KEYS = ("camera.look", "camera.fov", "camera.projection", "camera.yaw", "camera.pitch", "camera.roll")
PARAMETER_KEYS = tuple(dict.fromkeys(f"observer.{name}" for names in TRAJECTORY_PARAMETERS.values()
                                     for name in names))
RESET_TAU = {"observer.tau": 0.0}  # trajectory parameters are given at τ = 0


class TimeControl(QGroupBox):
    """The proper-time slider over the trajectory's range, play/pause and playing speed."""

    def __init__(self, model: SceneModel, player: Player, parent=None):
        super().__init__(parent)
        self.setTitle(self.tr("Proper time τ"))
        self.model = model
        self.player = player
        self.span: tuple[float, float] | None = None
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, TIME_STEPS)
        self.slider.setAccessibleName(self.tr("proper time τ"))
        self.slider.valueChanged.connect(self._on_slider)
        self.label = QLabel()
        self.label.setWordWrap(True)
        self.play_button = QPushButton()
        self.play_button.setObjectName("primary")
        self.play_button.clicked.connect(self.toggle_play)
        self.speed = QComboBox()
        self.speed.addItems(list(SPEEDS))
        self.speed.setCurrentText("1×")
        self.speed.currentTextChanged.connect(self._on_speed)
        self.speed.setToolTip(self.tr("1×: the whole range in {seconds} s").format(seconds=number(SECONDS_PER_SPAN, "g")))
        self.speed.setAccessibleName(self.tr("playing speed"))
        buttons = QHBoxLayout()
        buttons.addWidget(self.play_button, stretch=1)
        buttons.addWidget(QLabel(self.tr("speed")))
        buttons.addWidget(self.speed)
        layout = QVBoxLayout(self)
        layout.addWidget(self.slider)
        layout.addWidget(self.label)
        layout.addLayout(buttons)
        model.changed.connect(self._on_model_changed)
        player.playing_changed.connect(self._on_playing_changed)
        self._on_playing_changed(False)
        self._refresh()

    @property
    def rate(self) -> float:
        """Proper time per second of wall clock at the chosen speed."""
        if self.span is None:
            return 0.0
        return (self.span[1] - self.span[0]) / SECONDS_PER_SPAN * SPEEDS[self.speed.currentText()]

    def toggle_play(self) -> None:
        if self.player.playing:
            self.player.pause()
        else:
            self.player.play_tau(self.rate)

    def tau_at(self, position: int) -> float:
        low, high = self.span
        return low + (high - low) * position / TIME_STEPS

    def _on_slider(self, position: int) -> None:
        if self.span is not None:
            try:
                self.model.set("observer.tau", self.tau_at(position))
            except SceneError:
                self._refresh()

    def _on_speed(self, _text: str) -> None:
        if self.player.playing:
            self.player.play_tau(self.rate)

    def _on_playing_changed(self, playing: bool) -> None:
        self.play_button.setText(self.tr("❚❚  Pause") if playing else self.tr("▶  Play"))

    def _on_model_changed(self, keys) -> None:
        if any(key.startswith(("observer.", "spacetime.")) for key in keys):
            self._refresh()

    def _refresh(self) -> None:
        try:
            self.span, why = tau_span(self.model.scene), ""
        except FAILURES as error:  # a range the physics cannot work out: no slider, and say why
            self.span, why = None, self.tr("no proper-time range on this trajectory ({error})").format(
                error=one_line(error))
        tau = self.model.scene.observer.tau
        enabled = self.span is not None
        self.slider.setEnabled(enabled)
        self.play_button.setEnabled(enabled)
        if not enabled:
            self.label.setText(why or self.tr("τ does not change what a static or uniformly moving observer sees"))
            return
        low, high = self.span
        self.slider.blockSignals(True)
        self.slider.setValue(round((min(max(tau, low), high) - low) / (high - low) * TIME_STEPS))
        self.slider.blockSignals(False)
        self.label.setText(self.tr("τ = {tau} M   (slider from {low} to {high})").format(
            tau=number(tau, ".4g"), low=number(low, ".4g"), high=number(high, ".4g")))


class ObserverPanel(QWidget):
    """Motion and parameters (those of the chosen motion only), time, readouts, sky placement."""

    def __init__(self, model: SceneModel, player: Player, parent=None):
        super().__init__(parent)
        self.model = model
        layout = QVBoxLayout(self)
        self.motion = FieldGroup(self.tr("Motion"), model, ("observer.motion",) + PARAMETER_KEYS, resets=RESET_TAU)
        self.time = TimeControl(model, player)
        readout_box = QGroupBox(self.tr("The observer measures"))
        self.readout_form = readout_form = QFormLayout(readout_box)
        self.readouts: dict[str, QLabel] = {}
        for name, words in READOUT_NAMES.items():
            label = QLabel()
            label.setObjectName("readout")
            label.setWordWrap(True)
            label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
            self.readouts[name] = label
            readout_form.addRow(translate("ObserverPanel", words), label)
        self.placement = FieldGroup(self.tr("Placement on the sky"), model, PLACEMENT_KEYS)
        for widget in (self.motion, self.time, readout_box, self.placement):
            layout.addWidget(widget)
        layout.addStretch(1)
        model.changed.connect(self._refresh)
        self._refresh()

    def _refresh(self, _keys=()) -> None:
        motion = self.model.scene.observer.motion
        shown = {"observer.motion"} | {f"observer.{name}" for name in TRAJECTORY_PARAMETERS[motion]}
        self.motion.set_visible_keys(shown)
        texts = observer_readouts(self.model.view)  # flat spacetime: no r, no region
        for name, label in self.readouts.items():
            label.setText(texts.get(name, ""))
            self.readout_form.setRowVisible(label, name in texts)


class CameraPanel(QWidget):
    """Where the observer looks: the named view, the field of view, projection and offsets."""

    def __init__(self, model: SceneModel, parent=None):
        super().__init__(parent)
        layout = QVBoxLayout(self)
        self.camera = FieldGroup(self.tr("Camera"), model, CAMERA_KEYS)
        hints = QLabel(self.tr("In the view: drag to look around, wheel to zoom.\n"
                               "Keys: H at the hole, F forward, B backward, A away, S sideways."))
        hints.setObjectName("explanation")
        hints.setWordWrap(True)
        layout.addWidget(self.camera)
        layout.addWidget(hints)
        layout.addStretch(1)

