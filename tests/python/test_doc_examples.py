"""The code blocks a user would copy from README.md and docs/*.md, run as written (run by
scripts/test-fmu.sh), so that a broken example fails the tests.

Every fenced block tagged ``python`` or ``sh`` is one test: saved as a script (``example.py``,
run with this venv's ``python``; ``example.sh``, run with ``bash -e``) in a fresh directory laid
out like the checkout (``params/``, ``examples/``, ``scripts/`` and ``.venv`` linked from it,
``out/`` holding the FMUs that scripts/test-fmu.sh built), with the built ``beveloid`` command
line and the venv first on PATH. A block passes when its script exits with status 0.

A block that cannot run here says so in the docs, on the line just before its fence, with a
reason that the test reports as its skip reason (``pytest -rs`` lists them), the comment alone on
its line::

    <!-- doc-test: skip: needs a Dask scheduler on another machine -->

The one size knob, mechanical and the same everywhere: the number of values of a sweep axis,
``steps=N``, ``x_steps=N``, ``y_steps=N`` in Python and ``--steps N``, ``--x-steps N``,
``--y-steps N`` on a command line, is cut to ``BEVELOID_DOC_STEPS`` (default 2) where the block
asks for more. Nothing else of a block is changed.
"""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
CLI = Path(os.environ.get("BEVELOID_CLI", TARGET / "release" / "beveloid")).resolve()
FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out")).resolve()
STEPS = int(os.environ.get("BEVELOID_DOC_STEPS", "2"))
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
LANGS = {"python": "py", "sh": "sh"}
SKIP = re.compile(r"^<!--\s*doc-test:\s*skip:\s*(.+?)\s*-->\s*$")
FENCE = re.compile(r"^```(\w*)\s*$")


def blocks(path):
    """(line of the fence, language, marker line or None, text) of every fenced block."""
    lines = path.read_text(encoding="utf-8").splitlines()
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, lang = i, m.group(1)
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        before = lines[start - 1] if start > 0 else ""
        out.append((start + 1, lang, before, "\n".join(lines[start + 1 : j]) + "\n"))
        i = j + 1
    return out


def examples():
    return [
        pytest.param(path, line, lang, before, text, id=f"{path.relative_to(ROOT)}:{line}")
        for path in DOCS
        for line, lang, before, text in blocks(path)
        if lang in LANGS
    ]


def smaller(text):
    """The size knob: sweep axes of at most STEPS values."""

    def cut(m):
        return f"{m.group(1)}{min(int(m.group(2)), STEPS)}"

    text = re.sub(r"(\b(?:x_|y_)?steps\s*=\s*)(\d+)", cut, text)
    return re.sub(r"(--(?:x-|y-)?steps[ =])(\d+)", cut, text)


def checkout(tmp):
    """A directory laid out like the checkout, with a fresh out/ holding the built FMUs."""
    for name in ("params", "examples", "scripts", ".venv"):
        (tmp / name).symlink_to(ROOT / name)
    out = tmp / "out"
    out.mkdir()
    for fmu in FMU_DIR.glob("*.fmu"):
        (out / fmu.name).symlink_to(fmu.resolve())
    if (FMU_DIR / "fmi3").is_dir():
        (out / "fmi3").symlink_to((FMU_DIR / "fmi3").resolve())
    return tmp


def run(tmp, lang, text, timeout=1200):
    script = tmp / f"example.{LANGS[lang]}"
    script.write_text(text, encoding="utf-8")
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(CLI.parent), str(Path(sys.executable).parent), env.get("PATH", "")])
    env.pop("PYTHONPATH", None)
    cmd = [sys.executable, script.name] if lang == "python" else ["bash", "-e", script.name]
    return subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True, timeout=timeout)


def test_the_docs_have_examples():
    """The collection itself works: the README's fmpy and beveloid blocks are among the examples,
    and every skip marker sits right before a python or sh block (none is lost on an edit)."""
    ids = [p.id for p in examples()]
    assert len(ids) >= 10, ids
    readme = [text for line, lang, before, text in blocks(ROOT / "README.md") if lang == "python"]
    assert any("simulate_fmu" in t for t in readme) and any("beveloid.sweep(" in t for t in readme)
    for path in DOCS:
        lines = path.read_text(encoding="utf-8").splitlines()
        for k, line in enumerate(lines):
            if SKIP.search(line):
                nxt = lines[k + 1] if k + 1 < len(lines) else ""
                m = FENCE.match(nxt)
                assert m and m.group(1) in LANGS, f"{path.name}:{k + 1}: a skip marker not followed by a python or sh block"


def test_the_size_knob_is_mechanical():
    assert smaller('steps=146, x_steps=30,\n--steps 146 --x-steps 30 --y-steps=41 --steps 1') == (
        f"steps={min(146, STEPS)}, x_steps={min(30, STEPS)},\n--steps {min(146, STEPS)} "
        f"--x-steps {min(30, STEPS)} --y-steps={min(41, STEPS)} --steps 1"
    )


@pytest.mark.parametrize("path, line, lang, before, text", examples())
def test_example_runs_as_written(tmp_path, path, line, lang, before, text):
    skip = SKIP.search(before)
    if skip:
        pytest.skip(f"marked in {path.name}: {skip.group(1)}")
    if "beveloid " in text and not CLI.exists():
        pytest.fail(f"{CLI} is missing: cargo build --release --bin beveloid (scripts/test-fmu.sh does)")
    if ".fmu" in text and not (FMU_DIR / "beveloid_gear.fmu").exists():
        pytest.fail(f"{FMU_DIR}/beveloid_gear.fmu is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    r = run(checkout(tmp_path), lang, smaller(text))
    assert r.returncode == 0, (
        f"{path.name}:{line}: the example exited with status {r.returncode}\n"
        f"--- stdout\n{r.stdout[-4000:]}\n--- stderr\n{r.stderr[-8000:]}"
    )
    if lang == "python":
        # No stale checkpoint or lock of a sweep that finished.
        assert not list((tmp_path / "out").rglob(".sweep*")), list((tmp_path / "out").rglob(".sweep*"))
