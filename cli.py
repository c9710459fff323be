"""The ``ember-tamp`` command, runnable from a checkout as ``python cli.py ...``.

The installed console script ``ember-tamp`` runs the same application, :mod:`ember_tamp.cli`.
"""

from ember_tamp.cli import main

if __name__ == "__main__":
    main()
