# Copyright (c) 2026 The Data_dependent_triangulation authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The ddt program's progress display, which needs a terminal (a pseudo-terminal here)."""
import os
import pty
import subprocess

import numpy as np
import pytest
import scipy.spatial

pytestmark = pytest.mark.skipif("DDT_EXE" not in os.environ, reason="the ddt program is not built")


def run_on_a_terminal(args):
    """Runs the program with standard error on a pseudo-terminal; returns its status and text."""
    controller, terminal = pty.openpty()
    process = subprocess.Popen([os.environ["DDT_EXE"]] + args, stdout=subprocess.DEVNULL,
                               stderr=terminal)
    os.close(terminal)
    chunks = []
    while True:
        try:
            chunk = os.read(controller, 4096)
        except OSError:  # EIO: the program closed the terminal
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(controller)
    return process.wait(), b"".join(chunks).decode().replace("\r\n", "\n")


@pytest.fixture
def samples(tmp_path):
    p = np.random.default_rng(3).random((300, 2))
    path = tmp_path / "samples.csv"
    np.savetxt(path, np.column_stack([p, np.sin(4 * p[:, 0]) * p[:, 1]]), delimiter=",",
               header="x,y,f", comments="", fmt="%.17g")
    return str(path)


def test_optimize_shows_every_stage_on_a_terminal(samples, tmp_path):
    status, text = run_on_a_terminal(["optimize", "--input", samples, "--gradients", "local",
                                      "--report", str(tmp_path / "r.json")])
    assert status == 0, text
    lines = text.splitlines()
    stages = [line for line in lines if line.startswith("[")]
    assert stages[0].startswith("[1] initial triangulation ... ")
    points = np.loadtxt(samples, delimiter=",", skiprows=1)[:, :2]
    hull = len(scipy.spatial.ConvexHull(points).vertices)
    assert stages[0].endswith(" s (delaunay, %d triangles)" % (2 * len(points) - 2 - hull))
    assert any(line.startswith("[2] gradients (local) ... ") for line in stages)
    assert any("edge swaps, round 1 ... " in line and " swaps)" in line for line in stages)
    assert all(line.endswith(")") or line.endswith(" s") for line in stages), stages


def test_quiet_and_pipes_show_no_progress(samples, tmp_path):
    status, text = run_on_a_terminal(["fit", "--quiet", "--input", samples, "--report",
                                      str(tmp_path / "r.json")])
    assert status == 0
    assert "[1]" not in text
    assert "estimating the gradients" in text  # notes stay
    piped = subprocess.run([os.environ["DDT_EXE"], "fit", "--input", samples, "--report",
                            str(tmp_path / "r.json")], capture_output=True, text=True)
    assert piped.returncode == 0 and "[1]" not in piped.stderr


def test_an_error_starts_its_own_line_after_a_stage(tmp_path):
    path = tmp_path / "collinear.csv"
    path.write_text("x,y,f\n0,0,1\n1,1,2\n2,2,3\n3,3,4\n")
    status, text = run_on_a_terminal(["fit", "--input", str(path)])
    assert status == 2
    assert "\nerror: " in "\n" + text and " ... failed\n" in text, text


def test_reconstruct_shows_every_stage_and_keeps_notes_on_their_own_lines(tmp_path):
    scan = os.path.join(os.path.dirname(__file__), "..", "..", "data", "nefertiti.off")
    status, text = run_on_a_terminal(["reconstruct", "--input", scan, "--report",
                                      str(tmp_path / "r.json")])
    assert status == 0, text
    lines = text.splitlines()
    stages = [line.split(" ... ")[0] for line in lines if line.startswith("[")]
    assert stages == ["[1] read", "[2] components", "[3] denoising",
                      "[4] meshless parameterization", "[5] triangulation", "[6] edge swaps",
                      "[7] mesh parameterization", "[8] remeshing", "[9] smooth surface",
                      "[10] distances"], text
    assert all(line.endswith(" s") for line in lines if line.startswith("[")), text
    assert any(line.startswith("note: ") and "faces not used" in line for line in lines), text
    quiet, text = run_on_a_terminal(["reconstruct", "--quiet", "--input", scan])
    assert quiet == 0 and text == "", text


def test_reconstruct_names_the_piece_of_each_stage(tmp_path):
    # two copies of a scan, far apart: two pieces, each stage shown once per piece
    scan = os.path.join(os.path.dirname(__file__), "..", "..", "data", "nefertiti.off")
    points = np.array(open(scan).read().split()[4:4 + 3 * 299], dtype=float).reshape(-1, 3)
    cloud = tmp_path / "two.xyz"
    np.savetxt(cloud, np.vstack([points, points + [1000, 0, 0]]), fmt="%.17g")
    status, text = run_on_a_terminal(["reconstruct", "--input", str(cloud)])
    assert status == 0, text
    stages = [line.split(" ... ")[0].split("] ", 1)[1] for line in text.splitlines()
              if line.startswith("[")]
    pieces = ["denoising", "meshless parameterization", "triangulation", "edge swaps",
              "mesh parameterization", "remeshing", "smooth surface", "distances"]
    assert stages == (["read", "components"] + ["component 1 of 2: " + s for s in pieces]
                      + ["component 2 of 2: " + s for s in pieces]), text
    assert "(2 components)" in text, text
