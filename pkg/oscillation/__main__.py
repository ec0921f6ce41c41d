"""``python -m oscillation``: see :mod:`oscillation.cli`."""

if __name__ == "__main__":
    from oscillation.cli import main

    raise SystemExit(main())
