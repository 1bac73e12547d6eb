"""Archives checked before use and output files never left half-written (run by
scripts/test-fmu.sh):

- a truncated, corrupt or foreign ``.ssp`` gets an ``ArchiveError`` naming the file and what is
  wrong from ``check_ssp``, and from the command line (``libcosim``, ``ecos``) an error message
  and exit status 1 before any engine sees it (a truncated archive used to kill libcosim's
  child process with SIGBUS);
- the same for a truncated, corrupt or foreign ``.fmu`` where the chain takes its FMUs
  (``$BEVELOID_FMU_DIR``): ``ssp``, ``fmpy`` refuse it;
- ``--out``: written through a temporary file beside the target and renamed; after an error
  there is no target (an existing one is left as it was) and no temporary file.
"""

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import beveloid_chain as ch

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "chain.py"
FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
STOP = 0.01


def cli(*args, env=None, timeout=600):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, env={**os.environ, **(env or {})})


def assert_clean_error(proc, *fragments):
    """Exit status 1, one ``error:`` message with every fragment, no traceback."""
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr and 'File "' not in proc.stderr, proc.stderr
    assert proc.stderr.startswith("error: "), proc.stderr
    for f in fragments:
        assert str(f) in proc.stderr, (f, proc.stderr)


@pytest.fixture(scope="module")
def good_ssp(tmp_path_factory):
    return ch.write_ssp(ch.Chain(stop=STOP), tmp_path_factory.mktemp("good") / "good.ssp")


def truncated(src: Path, dst: Path, fraction=0.5) -> Path:
    data = src.read_bytes()
    dst.write_bytes(data[:int(len(data) * fraction)])
    return dst


def corrupted(src: Path, dst: Path, member: str) -> Path:
    """A copy with bytes of ``member``'s compressed data flipped (its CRC-32 no longer holds,
    or its deflate stream breaks); the archive's directory is intact."""
    data = bytearray(src.read_bytes())
    with zipfile.ZipFile(src) as z:
        info = z.getinfo(member)
    # The local header: 30 bytes, then the name and the extra field.
    start = info.header_offset + 30 + len(info.filename.encode()) + len(info.extra)
    for i in range(start + info.compress_size // 3, start + info.compress_size // 3 + 64):
        data[i] ^= 0x5A
    dst.write_bytes(bytes(data))
    return dst


def rezipped(src: Path, dst: Path, replace: dict) -> Path:
    """A copy with members replaced ({name: bytes}, None drops the member)."""
    with zipfile.ZipFile(src) as z, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as out:
        for name in z.namelist():
            if name in replace:
                if replace[name] is not None:
                    out.writestr(name, replace[name])
            else:
                out.writestr(name, z.read(name))
        for name, data in replace.items():
            if name not in z.namelist() and data is not None:
                out.writestr(name, data)
    return dst


# --- .ssp ------------------------------------------------------------------------------------


def bad_ssps(good: Path, tmp: Path):
    """(archive, fragments of the expected message) for each kind of damage."""
    ssd = zipfile.ZipFile(good).read("SystemStructure.ssd")
    gear_fmu = zipfile.ZipFile(good).read("resources/beveloid_gear.fmu")
    inner_bad = bytearray(gear_fmu)
    inner_bad = bytes(inner_bad[:len(inner_bad) // 2])
    return {
        "truncated": (truncated(good, tmp / "truncated.ssp"), ["truncated or damaged ZIP"]),
        "empty": (truncated(good, tmp / "empty.ssp", 0.0), ["empty file"]),
        "corrupt": (corrupted(good, tmp / "corrupt.ssp", "resources/beveloid_gear.fmu"),
                    ["resources/beveloid_gear.fmu"]),
        "not a zip": (_write(tmp / "text.ssp", b"SystemStructure, but not a ZIP archive"),
                      ["not a ZIP archive"]),
        "an FMU": (_copy(FMU_DIR / "beveloid_gear.fmu", tmp / "fmu.ssp"),
                   ["no SystemStructure.ssd in the archive"]),
        "broken SSD": (rezipped(good, tmp / "broken.ssp",
                                {"SystemStructure.ssd": b"<ssd:SystemStructureDescription ver"}),
                       ["SystemStructure.ssd is not well-formed XML"]),
        "foreign SSD": (rezipped(good, tmp / "foreign.ssp",
                                 {"SystemStructure.ssd": b"<html><body>hello</body></html>"}),
                        ["not an SSP archive"]),
        "missing FMU": (rezipped(good, tmp / "missing.ssp",
                                 {"resources/marine_propeller.fmu": None}),
                        ["component 'propeller'", "resources/marine_propeller.fmu",
                         "not in the archive"]),
        "truncated FMU inside": (
            rezipped(good, tmp / "inner.ssp", {"resources/beveloid_gear.fmu": inner_bad}),
            ["resources/beveloid_gear.fmu: truncated or damaged ZIP"]),
        "another system": (
            rezipped(good, tmp / "other.ssp", {"SystemStructure.ssd": ssd.replace(
                b'name="gear"', b'name="gearbox"').replace(b'Element="gear"',
                                                           b'Element="gearbox"')}),
            ["no component 'gear'"]),
    }


def _write(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


def _copy(src: Path, dst: Path) -> Path:
    shutil.copyfile(src, dst)
    return dst


def test_check_ssp_accepts_what_write_ssp_writes(good_ssp):
    comps = ch.check_ssp(good_ssp, {"gear": "beveloid_gear", "motor": "drive_motor",
                                    "propeller": "marine_propeller"})
    assert comps == {"motor": "resources/drive_motor.fmu",
                     "gear": "resources/beveloid_gear.fmu",
                     "propeller": "resources/marine_propeller.fmu"}


def test_check_ssp_names_the_file_and_the_damage(good_ssp, tmp_path):
    for kind, (path, fragments) in bad_ssps(good_ssp, tmp_path).items():
        with pytest.raises(ch.ArchiveError) as e:
            ch.check_ssp(path, {"gear": "beveloid_gear", "motor": "drive_motor",
                                "propeller": "marine_propeller"})
        message = str(e.value)
        assert message.startswith(f"{path}: "), (kind, message)
        for f in fragments:
            assert f in message, (kind, f, message)


@pytest.mark.parametrize("engine", ["libcosim", "ecos"])
@pytest.mark.parametrize("kind", ["truncated", "corrupt", "an FMU", "truncated FMU inside"])
def test_a_bad_ssp_is_refused_before_the_engine(engine, kind, good_ssp, tmp_path):
    path, fragments = bad_ssps(good_ssp, tmp_path)[kind]
    out = tmp_path / "result.npz"
    proc = cli(engine, path, "--stop", STOP, "--out", out)
    assert_clean_error(proc, path, *fragments)
    # The check's message, not the engine's ("libcosim on ... was killed by signal 7").
    assert "libcosim on" not in proc.stderr and "Ecos on" not in proc.stderr, proc.stderr
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []


def test_libcosim_in_process_refuses_a_truncated_ssp(good_ssp, tmp_path):
    """``run_libcosim`` (libcosim in the calling process, no child to crash instead) checks
    too: the truncated archive that killed libcosim's process is an ArchiveError here."""
    bad = truncated(good_ssp, tmp_path / "t.ssp")
    with pytest.raises(ch.ArchiveError, match="truncated"):
        ch.run_libcosim(bad, ch.Chain(stop=STOP))


def test_an_engine_failure_after_the_check_still_reaches_the_caller(good_ssp, tmp_path):
    """An archive that passes the check (intact, an SSP, its FMUs intact) but that libcosim
    refuses (a connection to a variable the FMU does not have): libcosim's own error, exit
    status 1, and nothing at --out."""
    ssd = zipfile.ZipFile(good_ssp).read("SystemStructure.ssd").replace(
        b'endConnector="load.torque"', b'endConnector="load.torq"').replace(
        b'name="load.torque"', b'name="load.torq"')
    bad = rezipped(good_ssp, tmp_path / "badconn.ssp", {"SystemStructure.ssd": ssd})
    ch.check_ssp(bad)
    out = tmp_path / "r.npz"
    proc = cli("libcosim", bad, "--stop", STOP, "--out", out)
    assert_clean_error(proc, f"libcosim on {bad}")
    assert len(proc.stderr.strip().splitlines()) >= 2, proc.stderr
    assert not out.exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


# --- .fmu ------------------------------------------------------------------------------------


@pytest.fixture()
def fmu_dir(tmp_path):
    """A copy of the chain's FMUs to damage."""
    d = tmp_path / "fmus"
    d.mkdir()
    for stem in ("beveloid_gear", "drive_motor", "marine_propeller", "flexible_shaft"):
        shutil.copyfile(FMU_DIR / f"{stem}.fmu", d / f"{stem}.fmu")
    return d


def damage_fmu(d: Path, kind: str):
    gear = d / "beveloid_gear.fmu"
    good = gear.read_bytes()
    if kind == "truncated":
        gear.write_bytes(good[:len(good) // 2])
        return ["truncated or damaged ZIP"]
    if kind == "corrupt":
        with zipfile.ZipFile(gear) as z:
            member = next(n for n in z.namelist() if n.startswith("binaries/linux64/"))
        tmp = d / "x.fmu"
        corrupted(gear, tmp, member)
        tmp.replace(gear)
        return [member]
    if kind == "another FMU":
        shutil.copyfile(d / "drive_motor.fmu", gear)
        return ["modelIdentifier 'drive_motor', expected 'beveloid_gear'"]
    if kind == "FMI 3.0":
        shutil.copyfile(FMU_DIR / "fmi3" / "beveloid_gear.fmu", gear)
        return ["fmiVersion '3.0'"]
    if kind == "no binary":
        with zipfile.ZipFile(gear) as z:
            drop = {n: None for n in z.namelist() if n.startswith("binaries/linux64/")}
        tmp = d / "x.fmu"
        rezipped(gear, tmp, drop)
        tmp.replace(gear)
        return ["no binaries/linux64/beveloid_gear.so"]
    if kind == "not an FMU":
        rezipped(gear, d / "x.fmu", {"modelDescription.xml": b"<ssd:SystemStructureDescription "
                                     b"xmlns:ssd='x'/>"}).replace(gear)
        return ["not <fmiModelDescription>", "not an FMU"]
    raise ValueError(kind)


FMU_DAMAGE = ["truncated", "corrupt", "another FMU", "FMI 3.0", "no binary", "not an FMU"]


@pytest.mark.parametrize("kind", FMU_DAMAGE)
def test_check_fmu_names_the_file_and_the_damage(kind, fmu_dir):
    fragments = damage_fmu(fmu_dir, kind)
    path = fmu_dir / "beveloid_gear.fmu"
    with pytest.raises(ch.ArchiveError) as e:
        ch.check_fmu(path, expect_identifier="beveloid_gear")
    assert str(e.value).startswith(f"{path}: ")
    for f in fragments:
        assert f in str(e.value), (f, str(e.value))
    # The good ones pass.
    assert ch.check_fmu(fmu_dir / "drive_motor.fmu", "drive_motor") == "drive_motor"


@pytest.mark.parametrize("kind", ["truncated", "corrupt", "another FMU"])
def test_a_bad_fmu_is_refused_by_ssp_and_fmpy(kind, fmu_dir, tmp_path):
    fragments = damage_fmu(fmu_dir, kind)
    env = {"BEVELOID_FMU_DIR": str(fmu_dir)}
    out_dir = tmp_path / "results"
    out_dir.mkdir()
    # ssp: no archive with the bad FMU in it, and an existing one is left as it was.
    existing = out_dir / "drivetrain.ssp"
    existing.write_bytes(b"the previous archive")
    proc = cli("ssp", existing, env=env)
    assert_clean_error(proc, fmu_dir / "beveloid_gear.fmu", *fragments)
    assert existing.read_bytes() == b"the previous archive"
    proc = cli("ssp", out_dir / "new.ssp", "--stages", "2", env=env)
    assert_clean_error(proc, fmu_dir / "beveloid_gear.fmu")
    # fmpy: refused before fmpy extracts or loads it.
    proc = cli("fmpy", "--stop", STOP, "--out", out_dir / "r.npz", env=env)
    assert_clean_error(proc, fmu_dir / "beveloid_gear.fmu", *fragments)
    assert sorted(p.name for p in out_dir.iterdir()) == ["drivetrain.ssp"]


# --- outputs ---------------------------------------------------------------------------------


def test_atomic_output_leaves_nothing_on_an_error(tmp_path):
    target = tmp_path / "a" / "result.bin"
    with pytest.raises(RuntimeError):
        with ch.atomic_output(target) as tmp:
            assert tmp.parent == target.parent and tmp != target
            tmp.write_bytes(b"half")
            raise RuntimeError("interrupted")
    assert not target.exists() and list(target.parent.iterdir()) == []
    with ch.atomic_output(target) as tmp:
        tmp.write_bytes(b"whole")
    assert target.read_bytes() == b"whole"
    # An interrupt (KeyboardInterrupt) keeps the old file as well.
    with pytest.raises(KeyboardInterrupt):
        with ch.atomic_output(target) as tmp:
            tmp.write_bytes(b"half")
            raise KeyboardInterrupt
    assert target.read_bytes() == b"whole"
    assert [p.name for p in target.parent.iterdir()] == ["result.bin"]
    # Permissions as a plain open() gives them, not mkstemp's private 0600.
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_save_result_keeps_the_name_and_leaves_nothing_on_an_error(tmp_path, monkeypatch):
    r = {"time": np.arange(3.0), "x": np.ones(3), "timing": {"engine": "test"}}
    ch.save_result(r, tmp_path / "r.data")  # no .npz appended
    assert [p.name for p in tmp_path.iterdir()] == ["r.data"]
    assert ch.load_result(tmp_path / "r.data")["timing"] == {"engine": "test"}

    def broken(f, **arrays):
        f.write(b"PK\x03\x04 half an archive")
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez", broken)
    with pytest.raises(OSError):
        ch.save_result(r, tmp_path / "new.npz")
    assert [p.name for p in tmp_path.iterdir()] == ["r.data"]


def test_a_crashed_engine_leaves_nothing_at_out(good_ssp, tmp_path, monkeypatch):
    """The child process killed halfway (here: a child that writes half a result and dies by
    SIGKILL): no file at --out, no temporary file beside it."""
    import beveloid_chain.libcosim as lc

    script = tmp_path / "child.py"
    script.write_text(
        "import os, signal, sys\n"
        "out = sys.argv[sys.argv.index('--out') + 1]\n"
        "d, n = os.path.split(out)\n"
        "open(os.path.join(d, '.' + n + '.x.part'), 'wb').write(b'half')\n"
        "open(out, 'wb').write(b'half')\n"
        "os.kill(os.getpid(), signal.SIGKILL)\n")
    real_run = subprocess.run

    def fake_run(cmd, **kw):
        return real_run([sys.executable, str(script), *cmd[3:]], **kw)

    monkeypatch.setattr(lc.subprocess, "run", fake_run)
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    with pytest.raises(ch.LibcosimError, match="killed by signal 9"):
        ch.run_libcosim_subprocess(good_ssp, ch.Chain(stop=STOP), out_dir / "r.npz")
    assert list(out_dir.iterdir()) == []


def test_an_engine_that_does_not_finish_is_stopped_and_leaves_nothing(good_ssp, tmp_path,
                                                                       monkeypatch):
    """The child process past its timeout: a LibcosimError saying so, nothing at --out."""
    import beveloid_chain.libcosim as lc

    real_run = subprocess.run

    def slow(cmd, **kw):
        return real_run([sys.executable, "-c", "import time; time.sleep(30)"], **kw)

    monkeypatch.setattr(lc.subprocess, "run", slow)
    out = tmp_path / "r.npz"
    with pytest.raises(ch.LibcosimError, match="did not finish within 1 s"):
        ch.run_libcosim_subprocess(good_ssp, ch.Chain(stop=STOP), out, timeout=1)
    assert list(tmp_path.iterdir()) == []
