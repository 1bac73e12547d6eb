#!/usr/bin/env python3
"""The marine drivetrain co-simulation chain: drive motor -> beveloid gear pair -> propeller.

The command line of the ``beveloid_chain`` package (python/beveloid_chain/, on the path of the
venv that scripts/python-env.sh makes); ``python scripts/chain.py --help`` lists the commands,
python/beveloid_chain/cli.py describes them:

    PY="$(scripts/python-env.sh)"
    "$PY" scripts/chain.py ssp out/drivetrain.ssp
    "$PY" scripts/chain.py compare --stop 0.5 [--out DIR]
"""

import sys

try:
    from beveloid_chain.cli import main
except ModuleNotFoundError as e:
    if e.name != "beveloid_chain":
        raise
    sys.exit("error: the beveloid_chain package is not importable: run scripts/chain.py with the "
             "venv's python, PY=\"$(scripts/python-env.sh)\"; \"$PY\" scripts/chain.py ...")

if __name__ == "__main__":
    sys.exit(main())
