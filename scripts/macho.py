#!/usr/bin/env python3
"""Mach-O libraries, read and written without Apple's tools (the macOS FMU binaries are built
here with zig and cannot be run here).

- `python3 scripts/macho.py fat OUT IN...` writes the universal (fat) library OUT from thin
  64-bit libraries, one per architecture (what `lipo -create` does). scripts/build-fmu.sh uses
  it for the FMI 2.0 `darwin64` binaries (x86_64 + arm64).
- `python3 scripts/macho.py show LIB` prints what `read` finds: per architecture the minimum
  macOS, the libraries it loads, the code signature and the number of exported symbols.

`read(data)` gives one `Slice` per architecture: its CPU name, the minimum macOS version
(LC_BUILD_VERSION or LC_VERSION_MIN_MACOSX), its install name (LC_ID_DYLIB), the libraries it
loads (every LC_*_DYLIB load command but the id), the names in its export trie (what dyld's
dlsym looks up), and its code signature: whether it is ad hoc and whether every page hash of
its CodeDirectory matches the file's bytes (macOS refuses an arm64 library without a valid
signature). tests/python/test_macos.py checks the packed FMUs with it.
"""

import hashlib
import os
import struct
import sys
from dataclasses import dataclass, field

FAT_MAGIC = 0xCAFEBABE
MH_MAGIC_64 = 0xFEEDFACF
CPU = {0x01000007: "x86_64", 0x0100000C: "arm64"}
# Slice alignment in a fat file, as a power of two (lipo's: the page size of the architecture).
ALIGN = {"x86_64": 12, "arm64": 14}

LC_SYMTAB = 0x2
LC_LOAD_DYLIB = 0xC
LC_ID_DYLIB = 0xD
LC_LOAD_WEAK_DYLIB = 0x80000018
LC_REEXPORT_DYLIB = 0x8000001F
LC_LAZY_LOAD_DYLIB = 0x20
LC_LOAD_UPWARD_DYLIB = 0x80000023
LC_CODE_SIGNATURE = 0x1D
LC_VERSION_MIN_MACOSX = 0x24
LC_BUILD_VERSION = 0x32
LC_DYLD_INFO = 0x22
LC_DYLD_INFO_ONLY = 0x80000022
LC_DYLD_EXPORTS_TRIE = 0x80000033
LOADS = {LC_LOAD_DYLIB, LC_LOAD_WEAK_DYLIB, LC_REEXPORT_DYLIB, LC_LAZY_LOAD_DYLIB, LC_LOAD_UPWARD_DYLIB}
PLATFORM_MACOS = 1

CSMAGIC_EMBEDDED_SIGNATURE = 0xFADE0CC0
CSMAGIC_CODEDIRECTORY = 0xFADE0C02
CS_ADHOC = 0x2
HASHES = {1: "sha1", 2: "sha256"}


@dataclass
class Signature:
    """The embedded code signature's CodeDirectory: ad hoc or not, and its page hashes' check."""

    adhoc: bool
    hash_type: str
    pages: int
    pages_valid: bool
    identifier: str


@dataclass
class Slice:
    """One architecture of a Mach-O library."""

    cpu: str
    minimum_macos: str | None = None
    install_name: str | None = None
    loads: list = field(default_factory=list)
    exports: set = field(default_factory=set)
    signature: Signature | None = None


def _uleb(data, i):
    value, shift = 0, 0
    while True:
        b = data[i]
        i += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if b < 0x80:
            return value, i


def _trie(data, start, size):
    """Every symbol name of an export trie (the node format of dyld's mach-o/loader.h)."""
    names, stack, seen = set(), [(0, b"")], set()
    while stack:
        off, prefix = stack.pop()
        if off in seen or off >= size:
            raise ValueError(f"malformed export trie at node {off}")
        seen.add(off)
        i = start + off
        terminal, i = _uleb(data, i)
        if terminal:
            names.add(prefix.decode())
        i += terminal
        count = data[i]
        i += 1
        for _ in range(count):
            end = data.index(b"\0", i)
            edge = data[i:end]
            child, i = _uleb(data, end + 1)
            stack.append((child, prefix + edge))
    return names


def _version(v):
    major, minor, patch = v >> 16, (v >> 8) & 0xFF, v & 0xFF
    return f"{major}.{minor}" + (f".{patch}" if patch else "")


def _signature(data, base, off, size):
    blob = data[base + off : base + off + size]
    magic, _length, count = struct.unpack(">III", blob[:12])
    if magic != CSMAGIC_EMBEDDED_SIGNATURE:
        raise ValueError(f"code signature magic {magic:#x}")
    for k in range(count):
        _type, boff = struct.unpack(">II", blob[12 + 8 * k : 20 + 8 * k])
        if struct.unpack(">I", blob[boff : boff + 4])[0] != CSMAGIC_CODEDIRECTORY:
            continue
        (_m, _l, _version, flags, hash_off, ident_off, _n_special, n_code, code_limit, hash_size,
         hash_type, _platform, page_log2) = struct.unpack(">IIIIIIIIIBBBB", blob[boff : boff + 40])
        name = HASHES.get(hash_type)
        if name is None:
            raise ValueError(f"unknown CodeDirectory hash type {hash_type}")
        page = 1 << page_log2 if page_log2 else code_limit
        code = data[base : base + code_limit]
        valid = n_code == (code_limit + page - 1) // page
        for p in range(n_code):
            want = blob[boff + hash_off + p * hash_size : boff + hash_off + (p + 1) * hash_size]
            got = hashlib.new(name, code[p * page : (p + 1) * page]).digest()[:hash_size]
            valid = valid and got == want
        ident = blob[boff + ident_off : blob.index(b"\0", boff + ident_off)].decode()
        return Signature(bool(flags & CS_ADHOC), name, n_code, valid, ident)
    raise ValueError("code signature without a CodeDirectory")


def _thin(data, base):
    magic, cputype, _sub, filetype, ncmds, _sizeofcmds, _flags, _res = struct.unpack(
        "<IiiIIIII", data[base : base + 32]
    )
    if magic != MH_MAGIC_64:
        raise ValueError(f"not a 64-bit little-endian Mach-O (magic {magic:#x})")
    if filetype != 6:
        raise ValueError(f"not a dynamic library (file type {filetype})")
    s = Slice(CPU.get(cputype & 0xFFFFFFFF, hex(cputype)))
    i = base + 32
    for _ in range(ncmds):
        cmd, size = struct.unpack("<II", data[i : i + 8])
        if cmd in LOADS or cmd == LC_ID_DYLIB:
            name_off = struct.unpack("<I", data[i + 8 : i + 12])[0]
            name = data[i + name_off : data.index(b"\0", i + name_off)].decode()
            if cmd == LC_ID_DYLIB:
                s.install_name = name
            else:
                s.loads.append(name)
        elif cmd == LC_BUILD_VERSION:
            platform, minos = struct.unpack("<II", data[i + 8 : i + 16])
            if platform == PLATFORM_MACOS:
                s.minimum_macos = _version(minos)
        elif cmd == LC_VERSION_MIN_MACOSX:
            s.minimum_macos = _version(struct.unpack("<I", data[i + 8 : i + 12])[0])
        elif cmd == LC_DYLD_EXPORTS_TRIE:
            off, n = struct.unpack("<II", data[i + 8 : i + 16])
            s.exports |= _trie(data, base + off, n)
        elif cmd in (LC_DYLD_INFO, LC_DYLD_INFO_ONLY):
            off, n = struct.unpack("<II", data[i + 40 : i + 48])
            if n:
                s.exports |= _trie(data, base + off, n)
        elif cmd == LC_CODE_SIGNATURE:
            off, n = struct.unpack("<II", data[i + 8 : i + 16])
            s.signature = _signature(data, base, off, n)
        i += size
    return s


def read(data):
    """The slices of a thin or universal Mach-O library."""
    if struct.unpack(">I", data[:4])[0] == FAT_MAGIC:
        n = struct.unpack(">I", data[4:8])[0]
        out = []
        for k in range(n):
            _cpu, _sub, off, _size, _align = struct.unpack(">iiIII", data[8 + 20 * k : 28 + 20 * k])
            out.append(_thin(data, off))
        return out
    return [_thin(data, 0)]


def fat(thin_libraries):
    """A universal library of thin 64-bit libraries (one per architecture), as lipo lays it out."""
    slices = []
    for lib in thin_libraries:
        (s,) = read(lib)
        if any(s.cpu == t.cpu for t, _ in slices):
            raise ValueError(f"two {s.cpu} libraries")
        slices.append((s, lib))
    header = struct.pack(">II", FAT_MAGIC, len(slices))
    offset = 8 + 20 * len(slices)
    body, entries = b"", b""
    for s, lib in slices:
        align = ALIGN[s.cpu]
        start = -(-(offset + len(body)) // (1 << align)) * (1 << align)
        body += b"\0" * (start - offset - len(body)) + lib
        _magic, cputype, cpusub = struct.unpack("<Iii", lib[:12])
        entries += struct.pack(">iiIII", cputype, cpusub, start, len(lib), align)
    return header + entries + body


def main(argv):
    if len(argv) >= 4 and argv[1] == "fat":
        libs = [open(p, "rb").read() for p in argv[3:]]
        data = fat(libs)
        tmp = argv[2] + ".tmp"
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, argv[2])
        return 0
    if len(argv) == 3 and argv[1] == "show":
        for s in read(open(argv[2], "rb").read()):
            sig = s.signature
            print(f"{s.cpu}: macOS >= {s.minimum_macos}, id {s.install_name}, loads {s.loads}, "
                  f"{len(s.exports)} exports, signature "
                  + (f"{'ad hoc' if sig.adhoc else 'identity'} {sig.hash_type} "
                     f"{sig.pages} pages {'valid' if sig.pages_valid else 'INVALID'}" if sig else "none"))
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
