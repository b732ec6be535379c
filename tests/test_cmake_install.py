"""`cmake --install` gives a package that find_package(p3p) finds (tests/cmake_consumer/)."""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.skipif(shutil.which("cmake") is None, reason="no cmake on PATH")
def test_installed_package_is_found_and_links(tmp_path):
    def run(*cmd):
        done = subprocess.run(cmd, capture_output=True, text=True)
        assert done.returncode == 0, " ".join(cmd) + "\n" + done.stdout + done.stderr
        return done.stdout

    prefix = tmp_path / "prefix"
    run("cmake", "-S", str(ROOT), "-B", str(tmp_path / "build"), f"-DCMAKE_INSTALL_PREFIX={prefix}")
    run("cmake", "--install", str(tmp_path / "build"))
    assert (prefix / "include" / "p3p" / "solve.hpp").is_file()
    run("cmake", "-S", str(ROOT / "tests" / "cmake_consumer"), "-B", str(tmp_path / "consumer"), f"-DCMAKE_PREFIX_PATH={prefix}")
    run("cmake", "--build", str(tmp_path / "consumer"))
    out = run(str(tmp_path / "consumer" / "consumer"))
    assert "identity found" in out
