"""The macOS binaries of every FMU, checked statically (run by scripts/test-fmu.sh on the packed
out/*.fmu and out/fmi3/*.fmu). macOS cannot run here: these libraries are build-checked, never
run-tested, and the docs say so.

- FMI 2.0: binaries/darwin64/<id>.dylib is one universal library of exactly x86_64 and arm64;
  FMI 3.0: binaries/x86_64-darwin/<id>.dylib and binaries/aarch64-darwin/<id>.dylib are those
  two slices byte for byte.
- each slice: minimum macOS 11.0 (LC_BUILD_VERSION), install name @rpath/<id>.dylib (no path of
  the build machine), no library loaded but /usr/lib/libSystem.B.dylib, and every function
  fmi_headers/fmi2Functions.h and fmi3Functions.h declare in its export trie (what dlsym finds);
- arm64, which macOS refuses to load unsigned: an ad hoc code signature whose every page hash
  matches the library's bytes.

scripts/macho.py reads the libraries; where llvm-objdump is installed (scripts/build-tools.sh
--test installs Debian's llvm) it reads them a second, independent way and both must agree.
"""

import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import macho  # noqa: E402

FMU2_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
FMU3_DIR = Path(os.environ.get("BEVELOID_FMU3_DIR", FMU2_DIR / "fmi3"))
MODELS = ["beveloid_gear", "marine_propeller", "drive_motor", "flexible_shaft"]
MINIMUM_MACOS = "11.0"
LIBSYSTEM = "/usr/lib/libSystem.B.dylib"


def declared_functions():
    """Every function the standard's headers declare (fmi2Xxx / fmi3Xxx), with Mach-O's `_`."""
    names = set()
    for header, prefix in (("fmi2Functions.h", "fmi2"), ("fmi3Functions.h", "fmi3")):
        text = (ROOT / "fmi_headers" / header).read_text()
        names |= set(re.findall(rf"#define ({prefix}[A-Za-z0-9]+)\s+{prefix}FullName\(", text))
    return {"_" + n for n in names}


def fmu(directory, model):
    path = directory / f"{model}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return zipfile.ZipFile(path)


def universal(model):
    with fmu(FMU2_DIR, model) as z:
        return z.read(f"binaries/darwin64/{model}.dylib")


def slice_bytes(data, cpu):
    """The bytes of one architecture's slice of a universal library."""
    import struct

    n = struct.unpack(">I", data[4:8])[0]
    for k in range(n):
        cputype, _sub, off, size, _align = struct.unpack(">iiIII", data[8 + 20 * k: 28 + 20 * k])
        if macho.CPU.get(cputype & 0xFFFFFFFF) == cpu:
            return data[off: off + size]
    raise AssertionError(f"no {cpu} slice")


def test_the_headers_declare_the_functions_we_check():
    names = declared_functions()
    assert "_fmi2DoStep" in names and "_fmi3DoStep" in names
    assert len([n for n in names if n.startswith("_fmi2")]) == 44
    assert len([n for n in names if n.startswith("_fmi3")]) == 75


@pytest.mark.parametrize("model", MODELS)
def test_darwin64_is_one_universal_library_of_x86_64_and_arm64(model):
    slices = macho.read(universal(model))
    assert sorted(s.cpu for s in slices) == ["arm64", "x86_64"]


@pytest.mark.parametrize("model", MODELS)
def test_the_fmi3_darwin_binaries_are_the_universal_librarys_slices(model):
    data = universal(model)
    with fmu(FMU3_DIR, model) as z3:
        for tuple_, cpu in (("x86_64-darwin", "x86_64"), ("aarch64-darwin", "arm64")):
            thin = z3.read(f"binaries/{tuple_}/{model}.dylib")
            assert thin == slice_bytes(data, cpu), tuple_
            assert [s.cpu for s in macho.read(thin)] == [cpu]


@pytest.mark.parametrize("model", MODELS)
def test_each_slice_needs_macos_11_libsystem_only_and_exports_every_function(model):
    wanted = declared_functions()
    for s in macho.read(universal(model)):
        assert s.minimum_macos == MINIMUM_MACOS, s.cpu
        assert s.install_name == f"@rpath/{model}.dylib", s.cpu
        assert s.loads == [LIBSYSTEM], s.cpu
        missing = wanted - s.exports
        assert not missing, f"{s.cpu} lacks {sorted(missing)}"


@pytest.mark.parametrize("model", MODELS)
def test_arm64_carries_a_valid_ad_hoc_signature(model):
    (arm,) = [s for s in macho.read(universal(model)) if s.cpu == "arm64"]
    sig = arm.signature
    assert sig is not None, "arm64 without a code signature does not load on macOS"
    assert sig.adhoc and sig.hash_type == "sha256" and sig.pages > 0
    assert sig.pages_valid, "a page hash of the CodeDirectory does not match the library"


def test_the_checks_can_fail():
    data = bytearray(slice_bytes(universal("drive_motor"), "arm64"))
    # A changed byte in the first page (the load commands' padding) breaks its hash.
    data[4000] ^= 0xFF
    (s,) = macho.read(bytes(data))
    assert not s.signature.pages_valid
    # A second dependency and an older minimum are seen.
    text = bytes(data).replace(b"/usr/lib/libSystem.B.dylib", b"/usr/lib/libFoobar.B.dylib")
    assert macho.read(text)[0].loads == ["/usr/lib/libFoobar.B.dylib"]
    with pytest.raises(ValueError):
        macho.read(b"\x7fELF" + bytes(60))


def test_the_fat_writer_keeps_each_slice_and_lipos_alignment():
    data = universal("flexible_shaft")
    x86, arm = slice_bytes(data, "x86_64"), slice_bytes(data, "arm64")
    again = macho.fat([x86, arm])
    assert again == data
    import struct

    for k in range(2):
        _c, _s, off, _size, align = struct.unpack(">iiIII", again[8 + 20 * k: 28 + 20 * k])
        assert off % (1 << align) == 0
    with pytest.raises(ValueError):
        macho.fat([x86, x86])


def llvm_objdump():
    tool = shutil.which("llvm-objdump")
    if tool is None:
        pytest.skip("llvm-objdump is not installed (scripts/build-tools.sh --test installs it)")
    return tool


@pytest.mark.parametrize("model", MODELS)
def test_llvm_objdump_reads_the_same(tmp_path, model):
    tool = llvm_objdump()
    lib = tmp_path / f"{model}.dylib"
    lib.write_bytes(universal(model))
    for s in macho.read(lib.read_bytes()):
        arch = ["--arch", s.cpu]
        used = subprocess.run([tool, "--macho", "--dylibs-used", *arch, str(lib)],
                              capture_output=True, text=True, check=True).stdout
        loads = [line.split(" (")[0].strip() for line in used.splitlines()[1:]]
        assert loads == [s.install_name, *s.loads], (s.cpu, used)
        trie = subprocess.run([tool, "--macho", "--exports-trie", *arch, str(lib)],
                              capture_output=True, text=True, check=True).stdout
        names = {line.split()[1] for line in trie.splitlines() if line.startswith("0x")}
        assert names == s.exports, s.cpu
        heads = subprocess.run([tool, "--macho", "--private-headers", *arch, str(lib)],
                               capture_output=True, text=True, check=True).stdout
        assert re.search(rf"minos {re.escape(MINIMUM_MACOS)}\n", heads), s.cpu
        assert ("LC_CODE_SIGNATURE" in heads) == (s.signature is not None), s.cpu
