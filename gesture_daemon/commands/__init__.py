"""CLI subcommands, one module each.

Owns: argument parsing and printing for one subcommand; the work itself lives in the layers.
Each module defines ``register(subparsers)``, which adds its parser and sets ``func`` to a
``run(args) -> int`` function. Raise ``UserInputError`` for bad input: the CLI prints one line and
exits 2, never a traceback.
"""
