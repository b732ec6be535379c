"""The p3p command line and the demo."""

import subprocess
import sys

from p3p.cli import main


def test_classify_prints_count_and_solutions(capsys):
    assert main(["classify", "1", "1", "3/2", "3/2", "4/3"]) == 0
    out = capsys.readouterr().out
    assert "physical        4 distinct" in out
    assert out.count("solution ") == 4


def test_classify_reports_bad_input_on_stderr(capsys):
    assert main(["classify", "1", "1", "0", "0", "3"]) == 2
    assert "r must lie in [-2, 2]" in capsys.readouterr().err


def test_classify_infinite_solution_set(capsys):
    assert main(["classify", "13689/7225", "10816/7225", "-32/65", "66/65", "240/169"]) == 0
    assert "infinitely many" in capsys.readouterr().out


def test_module_demo_runs():
    run = subprocess.run([sys.executable, "-m", "p3p"], capture_output=True, text=True, check=True)
    assert "Zhou-Wang Ex. 5.11 P4" in run.stdout and "design pose is among them" in run.stdout
