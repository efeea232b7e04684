"""Interoperation with other planning tools: unified-planning (up.py), from the
`aspexplain[up]` extra. It stands above the API, which it calls, and below the command line."""
