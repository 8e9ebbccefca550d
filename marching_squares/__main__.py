"""``python -m marching_squares`` runs the ``marching-squares`` command."""

from .cli import main

raise SystemExit(main())
