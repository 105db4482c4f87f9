"""The Python module against the command line: same reports, same errors."""

import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

import pytest

import clm

DATA = os.environ.get("CLM_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
CLM = os.environ.get("CLM_EXECUTABLE", "clm")


def cli(*args):
    r = subprocess.run([CLM, *args], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def test_a_plan_built_in_python_verifies_to_the_clis_report():
    # A user's own legs: two traversals of a 100 m path,
    # numbers as Fraction, int and "p/q".
    legs = [
        {"line": {"from": [0, -150], "to": [0, 150]}},
        {"line": {"from": [0, 150], "to": [Fraction(100), 150]}},
        {"line": {"from": [100, 150], "to": ["100", "-150"]}},
    ]
    scenario = {"path": {"pieces": [{"line": 100}]}, "w": 400, "f": 100, "v_gv": 5, "v_uav": Fraction(51, 2), "name": "mine"}
    report = clm.verify(scenario, plan={"legs": legs})
    with tempfile.TemporaryDirectory() as d:
        sc_file, plan_file = os.path.join(d, "mine.json"), os.path.join(d, "plan.json")
        with open(sc_file, "w") as f:
            json.dump({"path": {"pieces": [{"line": 100}]}, "w": 400, "f": 100, "v_gv": 5, "v_uav": "51/2", "name": "mine"}, f)
        with open(plan_file, "w") as f:
            json.dump({"legs": clm._exact_tree(legs)}, f)
        status, out, err = cli("verify", sc_file, "--plan", plan_file, "--json")
    assert status == 0, err
    assert report == json.loads(out)
    # Footprints of 100 m on x = 0 and x = 100 from y = -150 to 150 reach
    # y = +-200 and cover [0, 100] x [-200, 200] whole.
    assert report["spatial"]["gap_free"] is True


def test_the_scenarios_planner_from_a_file_gives_the_clis_report():
    sc = clm.Scenario(os.path.join(DATA, "r400.json"), v_uav=60, planner="clm-certified")
    status, out, err = cli("verify", os.path.join(DATA, "r400.json"), "--v-uav", "60", "--planner", "clm-certified", "--json")
    assert status == 0, err
    assert clm.verify(sc) == json.loads(out)
    plan = clm.plan(sc)
    assert plan["planner"] == "clm-certified" and len(plan["legs"]) > 0
    assert clm.verify(sc, plan=plan) == json.loads(out)


def test_teams_min_speed_and_timeline_match_the_cli():
    path = os.path.join(DATA, "straight.json")
    sc = clm.Scenario(path, uavs=2)
    team = clm.plan(sc)
    assert len(team["uavs"]) == 2
    # Certified at the scenario's 25 m/s, as `clm plan` does (two lanes need 10).
    assert team["complete_at"] == "25" and team["coverage"]["percent"]["lo"] == "100"
    _, out, _ = cli("min-speed", path, "--uavs", "2", "--tol", "1/4", "--json")
    assert clm.min_speed(sc, tol=Fraction(1, 4)) == json.loads(out)
    _, out, _ = cli("timeline", os.path.join(DATA, "worst_alternating.json"), "--json")
    assert clm.timeline(os.path.join(DATA, "worst_alternating.json")) == json.loads(out)


def test_bad_input_raises_value_error_with_the_cli_message():
    bad = {"path": {"pieces": [{"line": 100}]}, "w": 100, "f": 100, "v_gv": 5, "v_uav": 25}
    with pytest.raises(ValueError) as e:
        clm.Scenario(bad)
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(bad, f)
    status, _, err = cli("verify", f.name)
    os.unlink(f.name)
    assert status == 2
    assert str(e.value) in err
    with pytest.raises(ValueError, match="legs\\[1\\]: does not start where the previous leg ended"):
        clm.verify(os.path.join(DATA, "straight.json"),
                   plan={"legs": [{"line": {"from": [0, 0], "to": [1, 0]}}, {"line": {"from": [2, 0], "to": [3, 0]}}]})
    with pytest.raises(ValueError, match="exact"):
        clm.Scenario(os.path.join(DATA, "straight.json"), v_uav=22.5)


def test_render_writes_the_picture():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r400.svg")
        svg = clm.render(os.path.join(DATA, "r400.json"), out, at=150)
        assert os.path.getsize(out) > 1000 and svg.startswith("<?xml")


def test_ctrl_c_stops_a_long_verify_promptly():
    # random.json at the default 1e-3 pp takes tens of seconds.
    code = ("import clm, sys\n"
            "try:\n"
            f"    clm.verify({os.path.join(DATA, 'random.json')!r})\n"
            "except KeyboardInterrupt:\n"
            "    sys.exit(42)\n")
    child = subprocess.Popen([sys.executable, "-c", code], env=dict(os.environ))
    time.sleep(3)
    assert child.poll() is None, "finished before the interrupt"
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    assert child.wait(timeout=10) == 42
    assert time.monotonic() - sent < 5


def test_the_example_planner_runs_and_is_certified(tmp_path):
    example = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "verify_my_planner.py")
    r = subprocess.run([sys.executable, example, str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "gap free: True" in r.stdout
    assert (tmp_path / "toy_planner.svg").read_text().startswith("<")
    report = json.loads((tmp_path / "toy_report.json").read_text())
    # Traversals every f from f/2 leave no gap on a straight corridor.
    assert report["spatial"]["gap_free"] is True and report["spatial"]["gaps"] == []
