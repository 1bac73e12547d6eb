"""``python -m beveloid_chain``: the command line of scripts/chain.py."""

import sys

from .cli import main

sys.exit(main(prog="python -m beveloid_chain"))
