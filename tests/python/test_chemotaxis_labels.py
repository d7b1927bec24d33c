"""experiments/chemotaxis_labels.py: the calls the labeller and the classifier are compared on."""
import sys

from conftest import SOURCE

sys.path.insert(0, str(SOURCE / "experiments"))
from chemotaxis_labels import classified, labelled, trials_of  # noqa: E402


def trial(near_patch, far, near):
    return {"near_patch": {"class": near_patch}, "approach": {"far": {"class": far}, "near": {"class": near}}}


def test_claim_3s_switch_is_klinotaxis_far_then_tropotaxis_near_for_both_sides():
    assert classified(trial("stop", "klinotaxis", "tropotaxis"))["switch"] == "yes"
    assert classified(trial("stop", "tropotaxis", "klinotaxis"))["switch"] == "no"
    assert classified(trial("stop", "klinotaxis", "klinotaxis"))["switch"] == "no"
    row = {"agent": "a.json", "trial": "0", "near_patch": "orbit", "far_approach": "klinotaxis",
           "near_approach": "tropotaxis", "note": ""}
    assert labelled(row) == {"near_patch": "orbit", "far_approach": "klinotaxis", "near_approach": "tropotaxis",
                             "switch": "yes"}


def test_a_set_without_near_approach_labels_compares_no_switch():
    # The first set (docs/labels/chemotaxis_trials.csv) has no near_approach column.
    row = {"agent": "a.json", "trial": "0", "near_patch": "stop", "far_approach": "klinotaxis", "note": ""}
    assert labelled(row)["near_approach"] == "" and labelled(row)["switch"] == ""


def test_each_agent_is_played_once_per_labelled_trial_in_file_order():
    rows = [{"agent": a} for a in ("b.json", "b.json", "a.json", "b.json")]
    assert list(trials_of(rows).items()) == [("b.json", 3), ("a.json", 1)]
