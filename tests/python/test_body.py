"""evodyn.body makes the MJCF `evodyn body` writes."""
import pytest

import evodyn
from conftest import evodyn as cli


def test_a_varied_body_is_the_cli_file(tmp_path):
    cli("body", "--out", tmp_path / "cli.xml", "--legs", 2, "--leg-length", 1.4, "--range", 0.6)
    text = evodyn.body(out=tmp_path / "py.xml", legs=2, leg_length=1.4, range=0.6)
    assert (tmp_path / "py.xml").read_text() == text == (tmp_path / "cli.xml").read_text()
    assert "leg_R2" in text and "leg_R3" not in text


def test_a_bad_variation_raises_the_cli_message(tmp_path):
    done = cli("body", "--out", tmp_path / "bad.xml", "--legs", 9, check=False)
    with pytest.raises(evodyn.Error) as raised:
        evodyn.body(out=tmp_path / "bad.xml", legs=9)
    assert str(raised.value) == done.stderr.strip().removeprefix("evodyn: error: ")
    assert not (tmp_path / "bad.xml").exists()
