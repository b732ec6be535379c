"""The p3p command line and the demo."""

import json
import subprocess
import sys

import numpy as np

import p3p

from p3p.cli import main


def test_classify_prints_count_and_solutions(capsys):
    assert main(["classify", "1", "1", "3/2", "3/2", "4/3"]) == 0
    out = capsys.readouterr().out
    assert "physical        4 distinct" in out
    assert out.count("solution ") == 4
    assert "Gao component   C1 (TS1; our set 9): 4 by formula (7)" in out
    assert "margin          stable: the count holds within max-norm distance" in out
    assert main(["classify", "0.6", "0.5", "0", "0", "0"]) == 0  # Gao's S1: critical
    assert "margin          critical: on the lower-dimensional Zhou–Wang branch 11" in capsys.readouterr().out


def test_classify_json_holds_what_the_text_says(capsys):
    assert main(["classify", "1", "2", "7/5", "1/2", "1/2", "--json"]) == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["params"] == {"a": "1", "b": "2", "p": "7/5", "q": "1/2", "r": "1/2"}
    assert rec["count"] == len(rec["solutions"]) == 2 and rec["zhou_wang_branch"] == 8
    assert rec["sign_lists"]["GDL(f,1)"] == "+++++" and rec["gao_component"] == 1
    assert rec["margin"] == {"rho": "3/1024", "rho_float": 3 / 1024, "stable": True, "reason": None}
    assert main(["classify", "--json", "1", "1", "5/6", "-3/2", "1"]) == 0  # a negative value after --json
    assert json.loads(capsys.readouterr().out)["count"] == p3p.count_physical_solutions((1, 1, "5/6", "-3/2", 1)).count
    assert main(["classify", "1", "1", "1", "1", "1", "--json"]) == 0  # Gao's C10: on the border
    rec = json.loads(capsys.readouterr().out)
    assert rec["count"] == 1 and rec["margin"]["stable"] is False and rec["margin"]["reason"]


def test_classify_reports_bad_input_on_stderr(capsys):
    assert main(["classify", "1", "1", "0", "0", "3"]) == 2
    assert "r must lie in [-2, 2]" in capsys.readouterr().err


def test_classify_infinite_solution_set(capsys):
    assert main(["classify", "13689/7225", "10816/7225", "-32/65", "66/65", "240/169"]) == 0
    assert "infinitely many" in capsys.readouterr().out


def test_module_demo_runs():
    run = subprocess.run([sys.executable, "-m", "p3p"], capture_output=True, text=True, check=True)
    assert "Zhou-Wang Ex. 5.11 P4" in run.stdout and "design pose is among them" in run.stdout


import json  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import p3p  # noqa: E402

X_DOC = [[0.0, 0, 4], [1, 0, 5], [0, 1, 6]]  # R = I, t = 0 with bearings = the points


@pytest.mark.parametrize("verb", ["classify", "solve", "map", "reproduce", "demo"])
def test_every_verb_has_help_with_an_example(verb, capsys):
    with pytest.raises(SystemExit) as ex:
        main([verb, "--help"])
    assert ex.value.code == 0
    assert "example" in capsys.readouterr().out


def test_version_and_usage_errors(capsys):
    with pytest.raises(SystemExit) as ex:
        main(["--version"])
    assert ex.value.code == 0 and p3p.__version__ in capsys.readouterr().out
    with pytest.raises(SystemExit) as ex:
        main(["solve"])  # missing file
    err = capsys.readouterr().err
    assert ex.value.code == 2 and len(err.strip().splitlines()) == 1


def test_huge_and_malformed_values_are_one_line_errors(capsys, tmp_path):
    assert main(["classify", "1e40", "1", "1", "1", "1"]) == 0  # exact: any size is fine
    assert main(["classify", "1", "1", "x", "1", "1"]) == 2
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    assert main(["solve", str(bad)]) == 2
    missing = tmp_path / "missing.csv"
    missing.write_text("bAx,bAy\n1,2\n")
    assert main(["solve", str(missing)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and all(e.startswith("p3p: error:") for e in err)
    assert "missing column" in err[2]


def test_parameters_beyond_float_range_classify_without_warnings(capsys):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow warning from the float-side search
        assert main(["classify", "1e400", "1", "1", "1", "1"]) == 0
    out = capsys.readouterr().out
    assert "no real triangle has these sides" in out and "the algebraic count is 0 distinct" in out
    assert "margin          stable" in out


def test_solve_reads_json_csv_and_npz_alike(tmp_path, capsys):
    K = [[500.0, 0, 320], [0, 500, 240], [0, 0, 1]]
    X = np.array(X_DOC)
    px = (X[:, :2] / X[:, 2:]) * 500 + [320, 240]
    (tmp_path / "p.json").write_text(json.dumps([{"bearings": X_DOC, "points": X_DOC}, {"pixels": px.tolist(), "K": K, "points": X_DOC}]))
    header = ",".join([f"b{r}{c}" for r in "ABC" for c in "xyz"] + [f"X{r}{c}" for r in "ABC" for c in "xyz"])
    (tmp_path / "p.csv").write_text(header + "\n" + ",".join(str(v) for v in X.ravel().tolist() * 2) + "\n")
    np.savez(tmp_path / "p.npz", bearings=X[None], points=X[None])
    outs = []
    for name in ("p.json", "p.csv", "p.npz"):
        assert main(["solve", str(tmp_path / name), "--json"]) == 0
        outs.append(json.loads(capsys.readouterr().out))
    assert len(outs[0]) == 2 and outs[0][0]["count"] == outs[0][1]["count"] == 2
    for rows in outs:
        assert rows[0]["status"] == "ok" and rows[0]["count"] == len(p3p.solve(X, X))
        assert any(np.allclose(pz["R"], np.eye(3)) and np.allclose(pz["t"], 0) for pz in rows[0]["poses"])
    assert main(["solve", str(tmp_path / "p.json"), "--csv"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0].startswith("problem,status,count,pose,qw") and len(lines) == 5


def test_map_json_equals_the_oracle(tmp_path, capsys):
    args = ["map", "--x", "a", "1/3", "3", "--y", "p", "-1", "3/2", "--fix", "b=2", "q=1/2", "r=-1/3", "--res", "5", "--jobs", "1"]
    assert main(args + ["--json"]) == 0
    grid = json.loads(capsys.readouterr().out)
    for j, p in enumerate(grid["y_values"]):
        for i, a in enumerate(grid["x_values"]):
            truth = p3p.count_physical_solutions({"a": a, "b": 2, "p": p, "q": "1/2", "r": "-1/3"}).count
            assert grid["counts"][j][i] == truth
    assert main(["map", "--x", "p", "-3", "2", "--y", "q", "0", "1", "--fix", "a=1", "b=1", "--tie", "r=q"]) == 2
    assert "p must lie in [-2, 2]" in capsys.readouterr().err
    assert main(["map", "--x", "p", "0", "1", "--y", "q", "0", "1", "--fix", "a=1"]) == 2
    assert "missing" in capsys.readouterr().err


def test_map_and_demo_pictures(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    assert main(["map", "--res", "8", "--jobs", "1", "--out", str(tmp_path / "fig2.png")]) == 0
    assert (tmp_path / "fig2.png").stat().st_size > 10_000
    assert main(["demo", "--plot", str(tmp_path / "scene.png")]) == 0
    assert (tmp_path / "scene.png").stat().st_size > 10_000 and "Scene view" in capsys.readouterr().out


def _certify_problems(tmp_path):
    X = [[0.0, 0, 4], [1, 0, 5], [0, 1, 6]]
    Xd = [[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]]  # integer danger cylinder: an exact double root
    bd = [[p[0] - 3, p[1] + 4, p[2] - 7] for p in Xd]
    path = tmp_path / "p.json"
    path.write_text(json.dumps([{"bearings": X, "points": X}, {"bearings": bd, "points": Xd}]))
    return path


def test_solve_certify_reports_certificates_and_flags(tmp_path, capsys):
    path = _certify_problems(tmp_path)
    assert main(["solve", str(path), "--certify", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows[0]["certified_count"] == 2 and not rows[0]["critical"]
    assert rows[1]["critical"] and rows[1]["reason"] == "near_double" and rows[1]["certified_count"] is None
    assert any(p["near_double"] for p in rows[1]["poses"])
    assert main(["solve", str(path), "--certify", "--exact-fallback", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows[1]["exact"] and rows[1]["certified_count"] == p3p.exact_pose_count(
        np.array([[2.0, 4, -7], [-3, 9, -7], [-6, 8, -7]]), np.array([[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]]))
    assert main(["solve", str(path), "--certify"]) == 0
    assert "critical (near_double)" in capsys.readouterr().out
    with pytest.raises(SystemExit) as usage:  # the fallback decides certificates: it needs --certify
        main(["solve", str(path), "--exact-fallback"])
    assert usage.value.code == 2 and "--certify" in capsys.readouterr().err


def test_solve_certify_flags_belong_to_their_poses(tmp_path, capsys):
    # Each pose's flags come with it from one solve_certified call: the records' poses are
    # solve_certified's, in its order, with its flags.
    path = _certify_problems(tmp_path)
    assert main(["solve", str(path), "--certify", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    X, Xd = [[0.0, 0, 4], [1, 0, 5], [0, 1, 6]], [[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]]
    bd = [[p[0] - 3, p[1] + 4, p[2] - 7] for p in Xd]
    for row, (b, x) in zip(rows, [(X, X), (bd, Xd)]):
        poses, cert = p3p.solve_certified(b, x)
        assert row["count"] == len(poses) and row["certified_count"] == cert.count
        for rec, P in zip(row["poses"], poses):
            assert np.allclose(rec["R"], P.R, atol=0) and np.allclose(rec["t"], P.t, atol=0)
            assert (rec["boundary"], rec["near_double"]) == (P.boundary, P.near_double)


def test_reproduce_refuses_an_unknown_claim_prefix(tmp_path, capsys):
    assert main(["reproduce", "--quick", "--out", str(tmp_path), "--only", "bogus"]) == 2
    assert "no claim id starts with 'bogus'" in capsys.readouterr().err


def test_classify_instances_prints_the_certificate(tmp_path, capsys):
    assert main(["classify", "--file", str(_certify_problems(tmp_path))]) == 0
    out = capsys.readouterr().out.splitlines()
    assert "certified in floating point" in out[0] and "2 physical solutions" in out[0]
    assert "critical: near double" in out[1]
    assert main(["classify", "--file", str(_certify_problems(tmp_path)), "--json"]) == 0
    first, second = json.loads(capsys.readouterr().out)[:2]
    assert first == {"instance": 0, "status": "ok", "certified_count": 2, "critical": False, "reason": "certified",
                     "exact_count": 2}
    assert second["critical"] and second["reason"] == "near_double" and second["certified_count"] is None
    with pytest.raises(SystemExit) as usage:
        main(["classify", "1", "2"])
    assert usage.value.code == 2


def test_impossible_angles_are_said_so(capsys):
    assert main(["classify", "1", "1", "-2", "-2", "-2"]) == 0
    out = capsys.readouterr().out
    assert "no real camera has these angles" in out and "the algebraic count is 1 distinct" in out
    assert main(["classify", "1", "1", "-2", "-2", "-2", "--json"]) == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["geometric"] is False and rec["count"] == 1 and "angles" in rec["not_geometric_because"]
    assert not p3p.count_physical_solutions((1, 1, -2, -2, -2)).geometric
    assert p3p.classify((1, 1, "3/2", "3/2", "4/3")).geometric


def test_problem_files_that_are_not_say_what_they_are(tmp_path, capsys):
    (tmp_path / "empty.npy").write_bytes(b"")
    (tmp_path / "garbage.npy").write_bytes(b"not an array at all")
    np.save(tmp_path / "objects.npy", np.array([{"a": 1}], dtype=object))
    (tmp_path / "short.csv").write_text(",".join(
        [f"b{r}{c}" for r in "ABC" for c in "xyz"] + [f"X{r}{c}" for r in "ABC" for c in "xyz"]) + "\n1,2,3\n")
    (tmp_path / "folder.json").mkdir()
    expected = {"empty.npy": "the file is empty", "garbage.npy": "not in NumPy's .npy/.npz format",
                "objects.npy": "an array of Python objects", "short.csv": "row 2: no value in column(s) bBx",
                "folder.json": "a directory"}
    for name, message in expected.items():
        for verb in (["solve"], ["classify", "--file"]):
            assert main([*verb, str(tmp_path / name)]) == 2
            err = capsys.readouterr().err
            assert message in err and "pickle" not in err, (name, err)


def test_counts_and_seeds_out_of_range_are_refused(capsys):
    assert main(["map", "--res", "5000000"]) == 2
    assert "--res must be an int in [1, 10,000]" in capsys.readouterr().err
    assert main(["map", "--res", "4", "--jobs", "0"]) == 2
    assert "jobs must be >= 1" in capsys.readouterr().err
    assert main(["sweep", "--n", "1e30"]) == 2
    assert "at most 2^63 - 1 samples" in capsys.readouterr().err
    assert main(["sweep", "--n", "10**13", "--chunk", "1000"]) == 2
    assert "raise chunk" in capsys.readouterr().err
    X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6], [1, 1, 7], [2, 1, 5]])
    with pytest.raises(ValueError, match="seed must be in"):
        p3p.estimate_absolute_pose(X, X, threshold=1e-3, seed=2**70)
    with pytest.raises(ValueError, match="min_iterations must be in"):
        p3p.estimate_absolute_pose(X, X, threshold=1e-3, min_iterations=200, max_iterations=100)


def test_options_that_do_not_apply_are_refused(tmp_path, capsys):
    (tmp_path / "folder.png").mkdir()
    for argv, message in [
        (["classify", "1", "1", "1", "1", "1", "--jsn"], "unrecognized arguments: --jsn"),
        (["classify", "1", "1", "1", "1", "1", "--K", "1", "1", "1", "1"], "--K gives the intrinsics"),
        (["sweep", "--n", "1000", "--layout", "danger_cylinder", "--fov", "10"], "--fov and --depth draw random scenes"),
        (["sweep", "--n", "1000", "--delta", "1e-3"], "--delta moves a degenerate layout"),
        (["sweep", "--n", "1000", "--layout", "danger_cylinder", "--delta", "1e300"], "relative perturbation in [0, 1)"),
        (["map", "--res", "3", "--out", str(tmp_path / "no" / "x.png")], "no folder"),
        (["demo", "--plot", str(tmp_path / "folder.png")], "a folder"),
        (["reproduce", "--quick", "--only", "", "--out", str(tmp_path / "r")], "takes a claim id prefix"),
    ]:
        code = None
        try:
            code = main(argv)
        except SystemExit as usage:
            code = usage.code
        assert code == 2, argv
        assert message in capsys.readouterr().err, argv
    assert not (tmp_path / "r").exists()  # refused before anything was written


def test_written_paths_are_the_ones_reported(tmp_path, capsys):
    assert main(["map", "--res", "3", "--jobs", "1", "--npy", str(tmp_path / "counts")]) == 0
    assert (tmp_path / "counts.npy").is_file() and str(tmp_path / "counts.npy") in capsys.readouterr().err
    assert main(["map", "--res", "3", "--jobs", "1", "--x", "a", "1", "2", "--y", "b", "1", "2",
                 "--fix", "p=1", "--fix", "q=1", "r=1", "--json"]) == 0  # --fix given twice adds up
    assert json.loads(capsys.readouterr().out)["fixed"] == {"p": "1", "q": "1", "r": "1"}


def test_parallel_bearings_and_impossible_triangles_have_no_camera():
    assert not p3p.count_physical_solutions((1, 1, 2, 2, 2)).geometric
    assert "one line" in p3p.Params.of(1, 1, 2, 2, 2).not_geometric_because
    from p3p.scale import Slice, count_map

    s = Slice.parse("a", ("5", "6"), "b", ("1", "2"), {"p": "1", "q": "1", "r": "1"}, {}, 2)
    cmap = count_map(s, jobs=1)
    assert not cmap.realizable[0, 0]  # a = 21/4, b = 5/4: no triangle has these sides
    for j in range(2):
        for i in range(2):
            assert cmap.realizable[j, i] == p3p.Params.of(s.point(i, j)).is_geometric


def test_arguments_of_the_wrong_kind_are_refused():
    X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])
    with pytest.raises(TypeError, match="exact_fallback"):
        p3p.certify(X, X, exact_fallback="no")
    with pytest.raises(TypeError, match="exact_fallback"):
        p3p.certify_batch(X[None], X[None], exact_fallback="no")
    p3p.certify(X, X)  # the certificate of this outcome is now cached: the check stands all the same
    for wrong in (1, 0, "yes"):
        with pytest.raises(TypeError, match="exact_fallback"):
            p3p.solve_certified(X, X, exact_fallback=wrong)
    with pytest.raises(ValueError, match="threads must be in"):
        p3p.solve_batch(X[None], X[None], threads=2**70)
