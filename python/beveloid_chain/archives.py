"""Archives checked before any engine sees them, and output files that are never left
half-written.

``check_ssp(path)`` and ``check_fmu(path)`` read a ``.ssp`` or ``.fmu`` the way the engines will
and raise ``ArchiveError`` ("<file>: <what is wrong>") for a missing, truncated, corrupt or
foreign archive: not a ZIP archive, a ZIP archive cut short (no end-of-central-directory
record), a member whose data fail their CRC-32, a missing or unreadable
``SystemStructure.ssd`` / ``modelDescription.xml``, an SSP component whose FMU is not in the
archive, an FMU without Co-Simulation or without the binary for this platform. libcosim, for
one, does not check: a truncated archive killed its process with SIGBUS.

``atomic_output(path)`` gives a temporary file in the target's directory and renames it to the
target only when the block finishes; on an error (or an interrupt) the temporary file is
removed and an existing target is left as it was.
"""

from __future__ import annotations

import contextlib
import io
import os
import platform
import sys
import tempfile
import zipfile
import zlib
from pathlib import Path
from xml.etree import ElementTree

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSD = "SystemStructure.ssd"
MODEL_DESCRIPTION = "modelDescription.xml"


class ArchiveError(ValueError):
    """A .ssp or .fmu that cannot be used; the message names the file and what is wrong."""


def _binary_folder() -> tuple:
    """FMI 2.0 platform folder and library suffix of this machine."""
    machine = platform.machine().lower()
    bits = "64" if machine in ("x86_64", "amd64", "aarch64", "arm64") else "32"
    if sys.platform.startswith("linux"):
        return f"linux{bits}", ".so"
    if sys.platform == "darwin":
        return f"darwin{bits}", ".dylib"
    return f"win{bits}", ".dll"


def _open_zip(path: Path, label: str, data: bytes | None = None) -> zipfile.ZipFile:
    """The archive at ``path`` (or held in ``data``), its every member read and CRC-checked."""
    if data is None:
        if not path.exists():
            raise ArchiveError(f"{label}: no such file")
        if not path.is_file():
            raise ArchiveError(f"{label}: not a file")
        with open(path, "rb") as f:
            head = f.read(4)
        source = path
        size = path.stat().st_size
    else:
        head = data[:4]
        source = io.BytesIO(data)
        size = len(data)
    if size == 0:
        raise ArchiveError(f"{label}: empty file (0 bytes), not a ZIP archive")
    try:
        z = zipfile.ZipFile(source)
    except zipfile.BadZipFile as e:
        if head == b"PK\x03\x04":
            raise ArchiveError(
                f"{label}: truncated or damaged ZIP archive ({size} bytes: it starts as a ZIP "
                f"archive but its central directory cannot be read: {e})") from None
        raise ArchiveError(f"{label}: not a ZIP archive (it starts with {head!r})") from None
    except (OSError, ValueError) as e:
        raise ArchiveError(f"{label}: cannot be read as a ZIP archive: {e}") from None
    try:
        for info in z.infolist():
            if info.is_dir():
                continue
            try:
                with z.open(info) as member:
                    while member.read(1 << 20):
                        pass
            except zipfile.BadZipFile as e:
                raise ArchiveError(f"{label}: corrupt member {info.filename}: {e}") from None
            except (zlib.error, EOFError, OSError, NotImplementedError, RuntimeError) as e:
                # RuntimeError: an encrypted member; NotImplementedError: an unknown compression.
                raise ArchiveError(
                    f"{label}: member {info.filename} cannot be read (truncated or corrupt: "
                    f"{type(e).__name__}: {e})") from None
    except BaseException:
        z.close()
        raise
    return z


def _xml(z: zipfile.ZipFile, name: str, label: str) -> ElementTree.Element:
    try:
        text = z.read(name)
    except KeyError:
        raise ArchiveError(f"{label}: no {name} in the archive") from None
    try:
        return ElementTree.fromstring(text)
    except ElementTree.ParseError as e:
        raise ArchiveError(f"{label}: {name} is not well-formed XML ({e})") from None


def _check_fmu_zip(z: zipfile.ZipFile, label: str, expect_identifier: str | None) -> str:
    md = _xml(z, MODEL_DESCRIPTION, label)
    if md.tag != "fmiModelDescription":
        raise ArchiveError(f"{label}: {MODEL_DESCRIPTION} has the root element <{md.tag}>, "
                           "not <fmiModelDescription>: not an FMU")
    version = md.get("fmiVersion")
    if version != "2.0":
        raise ArchiveError(f"{label}: fmiVersion {version!r}; the chain's engines load FMI 2.0 "
                           "FMUs (out/*.fmu, not out/fmi3/)")
    cs = md.find("CoSimulation")
    if cs is None or not cs.get("modelIdentifier"):
        raise ArchiveError(f"{label}: no <CoSimulation> with a modelIdentifier: the chain needs "
                           "Co-Simulation FMUs")
    ident = cs.get("modelIdentifier")
    if expect_identifier is not None and ident != expect_identifier:
        raise ArchiveError(f"{label}: modelIdentifier {ident!r}, expected "
                           f"{expect_identifier!r}: a different FMU")
    folder, suffix = _binary_folder()
    binary = f"binaries/{folder}/{ident}{suffix}"
    if binary not in z.namelist():
        raise ArchiveError(f"{label}: no {binary}: the FMU has no binary for this platform")
    return ident


def check_fmu(path, expect_identifier: str | None = None) -> str:
    """Checks the FMU at ``path`` (see the module); its modelIdentifier."""
    path = Path(path)
    with _open_zip(path, str(path)) as z:
        return _check_fmu_zip(z, str(path), expect_identifier)


def check_ssp(path, expect_components: dict | None = None) -> dict:
    """Checks the SSP archive at ``path`` (see the module), every FMU inside it too; ``expect``:
    {component name: modelIdentifier} that it must contain. Returns {component: source}."""
    path = Path(path)
    label = str(path)
    with _open_zip(path, label) as z:
        ssd = _xml(z, SSD, label)
        if ssd.tag != f"{{{SSD_NS}}}SystemStructureDescription":
            raise ArchiveError(f"{label}: {SSD} has the root element {ssd.tag}, not an SSP 1.0 "
                               "SystemStructureDescription: not an SSP archive")
        if ssd.get("version") != "1.0":
            raise ArchiveError(f"{label}: SSP version {ssd.get('version')!r}, expected '1.0'")
        components = {}
        for c in ssd.iter(f"{{{SSD_NS}}}Component"):
            name, source = c.get("name"), c.get("source")
            if not name or not source:
                raise ArchiveError(f"{label}: a component without a name or source")
            components[name] = source
        if not components:
            raise ArchiveError(f"{label}: {SSD} has no components")
        names = set(z.namelist())
        identifiers = {}
        for name, source in components.items():
            member = source.removeprefix("./")
            if member not in names:
                raise ArchiveError(f"{label}: component {name!r}: its FMU {source} is not in "
                                   "the archive")
            inner = f"{label}: {member}"
            with _open_zip(Path(member), inner, data=z.read(member)) as fz:
                identifiers[name] = _check_fmu_zip(fz, inner, None)
        for name, ident in (expect_components or {}).items():
            if name not in components:
                raise ArchiveError(f"{label}: no component {name!r} (it has "
                                   f"{', '.join(sorted(components))})")
            if identifiers[name] != ident:
                raise ArchiveError(f"{label}: component {name!r} is the FMU "
                                   f"{identifiers[name]!r}, expected {ident!r}")
    return components


@contextlib.contextmanager
def atomic_output(path):
    """``with atomic_output(target) as tmp:`` write ``tmp`` (a path in the target's directory);
    it becomes ``target`` when the block ends without an error, else it is removed."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    os.close(fd)
    tmp = Path(tmp)
    # mkstemp's file is private (0600); the target gets what a plain open() would give it.
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise
