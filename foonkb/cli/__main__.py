"""``python -m foonkb.cli``: the ``foonkb`` command."""

from foonkb.cli import main

main()
