"""The evented model and the one-control-per-field widgets: both directions, and refusals."""

import pytest
from PySide6.QtCore import Qt

from relviz.gui.controls import BoolControl, ChoiceControl, FieldGroup, NumberControl, field_control
from relviz.gui.model import SceneModel
from relviz.scene import Scene, SceneError


@pytest.fixture
def model(light_scene):
    return SceneModel(light_scene)


def test_a_batch_emits_once_with_the_changed_keys_and_nothing_when_nothing_changes(model):
    seen = []
    model.changed.connect(seen.append)
    model.update({"observer.r": 12.0, "camera.fov": 90.0, "effects.doppler": False})
    model.update({"observer.r": 12.0})
    assert seen == [frozenset({"observer.r", "effects.doppler"})]
    assert model.view.observer.r == 12.0


def test_a_refused_change_names_the_field_and_leaves_the_scene(model):
    refused = []
    model.refused.connect(refused.append)
    before = model.scene
    with pytest.raises(SceneError, match="observer.r"):
        model.set("observer.r", 1.5)  # a static observer needs r > 2
    with pytest.raises(SceneError, match="observer.tau"):
        model.update({"observer.motion": "free-fall", "observer.tau": 1e6})  # past the singularity
    assert model.scene is before and [error.field for error in refused] == ["observer.r", "observer.tau"]


@pytest.mark.parametrize("failure", [OverflowError("(34, 'Numerical result out of range')"),
                                     RecursionError("maximum recursion depth exceeded"),
                                     RuntimeError("Required step size is less than spacing")])
def test_a_failure_that_escapes_validation_is_still_a_refusal_naming_the_field(model, monkeypatch, failure):
    """The backstop behind Scene.validate: whatever a change or a view raises, the model refuses it
    as a SceneError (announced on ``refused``) and keeps its scene."""
    def fail(*args, **kwargs):
        raise failure

    refused = []
    model.refused.connect(refused.append)
    before = model.scene
    monkeypatch.setattr(Scene, "with_changes", fail)
    with pytest.raises(SceneError) as caught:
        model.set("observer.r", 12.0)
    assert caught.value.field == "observer.r" and str(failure) in str(caught.value)
    monkeypatch.undo()
    monkeypatch.setattr("relviz.gui.model.View.from_scene", fail)
    with pytest.raises(SceneError):
        model.replace(Scene())
    assert model.scene is before and len(refused) == 2 and "\n" not in str(refused[1])


def test_number_control_refuses_bad_text_visibly_and_accepts_a_correction(qtbot, model):
    control = NumberControl(model, "observer.r")
    qtbot.addWidget(control)
    control.show()
    for text, words in (("-1", "observer.r: must be in (0, 1e+12]"), ("abc", "observer.r: expected a number"),
                        ("1.5", "observer.r: a static observer needs r > 2")):
        control.line_edit.setText(text)
        control.line_edit.editingFinished.emit()
        assert control.error_label.isVisible() and words in control.error_label.text()
        assert control.line_edit.text() == text and control.line_edit.property("refused")
        assert model.scene.observer.r == 10.0
    control.line_edit.setText("12.5")
    qtbot.keyClick(control.line_edit, Qt.Key.Key_Return)
    assert model.scene.observer.r == 12.5 and not control.error_label.isVisible()
    model.set("observer.r", 7.0)
    assert control.line_edit.text() == "7"


def test_slider_follows_the_field_and_approaches_an_open_end(qtbot, model):
    model.update({"spacetime.mass": 0.0, "observer.motion": "uniform"})
    control = NumberControl(model, "observer.speed")
    qtbot.addWidget(control)
    control.slider.setValue(control.slider.maximum())
    assert 0.999 < model.scene.observer.speed < 1.0  # [0, 1): the top of the slider stays below 1
    model.set("observer.speed", 0.25)
    assert control.slider.value() == control.slider.maximum() // 4


def test_bool_and_choice_controls_work_both_ways(qtbot, model):
    switch = field_control(model, "effects.lensing")
    choice = field_control(model, "camera.projection")
    assert isinstance(switch, BoolControl) and isinstance(choice, ChoiceControl)
    for widget in (switch, choice):
        qtbot.addWidget(widget)
    switch.check_box.click()
    assert model.scene.effects.lensing is False
    choice.combo.activated.emit(choice.combo.findData("rectilinear"))
    assert model.scene.camera.projection == "rectilinear"
    model.update({"effects.lensing": True, "camera.projection": "stereographic"})
    assert switch.check_box.isChecked() and choice.combo.currentText() == "stereographic"


def test_a_choice_refused_by_a_rule_between_fields_says_which_and_snaps_back(qtbot, model):
    motion = ChoiceControl(model, "observer.motion")
    qtbot.addWidget(motion)
    model.set("observer.r", 2.5)
    motion.combo.setCurrentText("circular")
    motion.combo.activated.emit(motion.combo.findData("circular"))  # circular orbits need r > 3
    assert "observer.r" in motion.error_label.text() and motion.combo.currentText() == "static"
    assert model.scene.observer.motion == "static"


def test_resets_go_with_the_change(qtbot, model):
    model.update({"observer.motion": "free-fall", "observer.tau": 5.0})
    group = FieldGroup("Motion", model, ("observer.r",), resets={"observer.tau": 0.0})
    qtbot.addWidget(group)
    group.controls["observer.r"].submit("20")
    assert (model.scene.observer.r, model.scene.observer.tau) == (20.0, 0.0)


def test_every_field_has_a_control(qtbot, model):
    from relviz.scene import FIELDS

    for key, spec in FIELDS.items():
        if spec.type is str and not spec.choices:
            continue  # the title is not edited in the window
        widget = field_control(model, key)
        qtbot.addWidget(widget)
        assert key in widget.toolTip()


def test_scene_default_is_valid_for_the_model():
    assert SceneModel(Scene()).view.observer.r == 10.0
