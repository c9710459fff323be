"""``python -m ember_tamp`` is the ``ember-tamp`` command."""

from ember_tamp.cli import main

main()
