"""The crowd benchmark's scenes (scenarios/crowds/) are what scripts/make_crowd_scenes.py
makes from the data folder, and they load as scenarios."""
import os
import pathlib
import subprocess
import sys

import centibug

HERE = pathlib.Path(__file__).resolve().parent
SOURCE_DIR = HERE.parent.parent
CROWDS = SOURCE_DIR / "scenarios" / "crowds"


def test_the_committed_scenes_are_what_the_script_makes(tmp_path):
    out = tmp_path / "crowds"
    subprocess.run([sys.executable, str(SOURCE_DIR / "scripts" / "make_crowd_scenes.py"),
                    "--out", str(out)], check=True, env=dict(os.environ))
    made = sorted(p.name for p in out.iterdir())
    committed = sorted(p.name for p in CROWDS.glob("*.yaml"))
    assert made == committed
    for name in made:
        assert (out / name).read_bytes() == (CROWDS / name).read_bytes(), name
    recorded = [n for n in made if n.startswith(("eth_", "hotel_"))]
    assert len(recorded) >= 60  # issue 11: at least 60 windows of the recordings
    assert any(n.startswith("synthetic_") for n in made)


def test_every_scene_loads():
    # The loader checks every field and refuses a chain that overlaps a pedestrian at t = 0.
    loaded = 0
    for path in sorted(CROWDS.glob("*.yaml")):
        centibug.load_scenario(str(path))
        loaded += 1
    assert loaded >= 96
