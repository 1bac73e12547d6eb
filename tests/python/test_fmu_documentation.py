"""Every FMU's documentation/index.html tells the truth about its own archive (issue 23 item 3).

It is generated per FMU and per FMI version from the tables the model description comes from;
this test reads each of the eight packed archives (out/*.fmu, out/fmi3/*.fmu) as an importer
would and checks the page against the archive itself:
- the standard it names is the model description's fmiVersion, and the interfaces it names are
  exactly the <CoSimulation>/<ModelExchange> elements present;
- the binaries it lists are exactly the files under binaries/, and for each Linux library the
  glibc it states is the newest GLIBC_ version the library needs (read here with readelf -V,
  independently of the generator's byte scan; readelf reads every ELF machine), and for each
  macOS library the macOS it states is the newest minimum of its slices (read with
  scripts/macho.py, independently of the generator's Rust reader) with the note that macOS
  builds are never run here;
- its variable table has one row per model variable (FMI 3.0's independent `time` aside), with
  the same name, value reference, type element, causality and variability as
  modelDescription.xml;
- it states nothing of another standard's platforms or functions' names in its own prose.
"""

import os
import re
import subprocess
import zipfile
from html.parser import HTMLParser
from pathlib import Path
from xml.etree import ElementTree

import pytest

ROOT = Path(__file__).resolve().parents[2]
import sys  # noqa: E402

sys.path.insert(0, str(ROOT / "scripts"))
import macho  # noqa: E402

FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
FMU3_DIR = Path(os.environ.get("BEVELOID_FMU3_DIR", FMU_DIR / "fmi3"))
MODELS = ["beveloid_gear", "marine_propeller", "drive_motor", "flexible_shaft"]
ARCHIVES = [(FMU_DIR, m, "2.0") for m in MODELS] + [(FMU3_DIR, m, "3.0") for m in MODELS]


class Page(HTMLParser):
    """The page's text, its list items and its table rows."""

    def __init__(self):
        super().__init__()
        self.items, self.rows, self.text = [], [], []
        self._li = self._cell = None
        self._row = None

    def handle_starttag(self, tag, attrs):
        if tag == "li":
            self._li = []
        elif tag == "tr":
            self._row = []
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag == "li" and self._li is not None:
            self.items.append("".join(self._li))
            self._li = None
        elif tag in ("td", "th") and self._cell is not None:
            self._row.append("".join(self._cell))
            self._cell = None
        elif tag == "tr" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        self.text.append(data)
        for part in (self._li, self._cell):
            if part is not None:
                part.append(data)


def read(directory, model):
    path = directory / f"{model}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    with zipfile.ZipFile(path) as z:
        page = Page()
        page.feed(z.read("documentation/index.html").decode())
        xml = ElementTree.fromstring(z.read("modelDescription.xml"))
        binaries = {n: z.read(n) for n in z.namelist() if n.startswith("binaries/") and not n.endswith("/")}
    return page, xml, binaries


def newest_glibc(library: bytes, tmp_path: Path):
    so = tmp_path / "lib.so"
    so.write_bytes(library)
    out = subprocess.run(["readelf", "-W", "-V", str(so)], capture_output=True, text=True, check=True).stdout
    versions = [tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", out)]
    return ".".join(map(str, max(versions))) if versions else None


@pytest.mark.parametrize("directory,model,version", ARCHIVES, ids=[f"fmi{v}-{m}" for _, m, v in ARCHIVES])
def test_the_page_describes_its_own_archive(directory, model, version, tmp_path):
    page, xml, binaries = read(directory, model)
    text = "".join(page.text)
    assert xml.get("fmiVersion") == version
    interfaces = [name for tag, name in [("CoSimulation", "Co-Simulation"), ("ModelExchange", "Model Exchange")]
                  if xml.find(tag) is not None]
    assert f"FMI {version}: {' and '.join(interfaces)};" in text
    other = "3.0" if version == "2.0" else "2.0"
    assert f"FMI {other}" not in text

    listed = {}
    for item in page.items:
        path, _, what = item.partition(": ")
        listed[path] = what
    assert set(listed) == set(binaries), (listed, list(binaries))
    for path, what in listed.items():
        folder = path.split("/")[1]
        if path.endswith(".so"):
            want = newest_glibc(binaries[path], tmp_path)
            assert want is not None, path
            assert what.endswith(f", needs glibc {want} or later"), (path, what)
            assert what.startswith("Linux, "), (path, what)
        elif path.endswith(".dylib"):
            minimum = max((s.minimum_macos for s in macho.read(binaries[path])),
                          key=lambda v: tuple(int(x) for x in v.split(".")))
            assert what.startswith("macOS, "), (path, what)
            assert f", needs macOS {minimum} or later (built and checked here, never run" in what, \
                (path, what)
        else:
            assert "glibc" not in what and "macOS" not in what, (path, what)
        arch = {"linux64": "x86_64", "win64": "x86_64", "x86_64-linux": "x86_64",
                "x86_64-windows": "x86_64", "aarch64-linux": "aarch64", "darwin64": "arm64",
                "x86_64-darwin": "x86_64", "aarch64-darwin": "arm64"}[folder]
        assert arch in what, (path, what)

    header, *rows = [r for r in page.rows if r]
    assert header[:5] == ["vr", "name", "type", "causality", "variability"]
    if version == "2.0":
        variables = [(sv.get("name"), sv.get("valueReference"), sv[0].tag, sv.get("causality"), sv.get("variability"))
                     for sv in xml.find("ModelVariables")]
    else:
        # FMI 3.0 declares the independent variable `time` too, which no table row describes.
        variables = [(v.get("name"), v.get("valueReference"), v.tag, v.get("causality"), v.get("variability"))
                     for v in xml.find("ModelVariables") if v.get("causality") != "independent"]
    assert [(r[1], r[0], r[2], r[3], r[4]) for r in rows] == variables
