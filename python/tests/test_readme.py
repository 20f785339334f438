# Copyright (c) 2026 The Data_dependent_triangulation authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The README's Python quick start runs as written."""
import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_the_readme_quick_start_runs(capsys):
    section = README.read_text().split("## The Python module `ddt`", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 1
    exec(compile(blocks[0], str(README), "exec"), {})
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "(5, 5) (5, 5, 2) (1, 2, 2)"
    assert len(lines) == 3 and "swaps; energy" in lines[1]
    assert lines[2].startswith("(3200, 3) ")  # 2 n - 2 - h triangles: n = 41^2, h = 160


def test_the_readme_cpp_quick_start_is_the_example_that_ctest_runs():
    section = README.read_text().split("## C++ quick start", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```cpp\n(.*?)```", section, re.S)
    example = README.parent / "examples" / "quick_start.cpp"
    assert blocks == [example.read_text()]


def test_the_version_is_the_projects():
    import ddt
    cmake = (README.parent / "CMakeLists.txt").read_text()
    assert re.search(r"project\(Data_dependent_triangulation VERSION ([0-9.]+)", cmake).group(1) \
        == ddt.__version__
