"""The installed version of aspexplain (`aspexplain.__version__`, `aspexplain --version`)."""

from __future__ import annotations


def installed_version() -> str:
    """The installed version, from the package's metadata: the `Version:` line of the
    METADATA file in the first `aspexplain-*.dist-info` folder on sys.path, which is where
    importlib.metadata finds it too. Reading that file directly spares `--version` the 50 ms
    that importing importlib.metadata costs (email, zipfile, csv, ...); anything else (an egg,
    a zip archive, two dist-info folders in one place) is left to importlib.metadata."""
    import os
    import sys

    for entry in sys.path:
        try:
            found = [name for name in os.listdir(entry or ".")
                     if name.startswith("aspexplain-") and name.endswith(".dist-info")]
        except OSError:
            continue
        if len(found) == 1:
            try:
                with open(os.path.join(entry, found[0], "METADATA"), encoding="utf-8") as file:
                    for line in file:
                        if line.startswith("Version:"):
                            return line.removeprefix("Version:").strip()
                        if not line.strip():
                            break  # the end of the headers
            except OSError:
                pass
        if found:
            break
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("aspexplain")
    except PackageNotFoundError:  # running from a source tree that was never installed
        return "0+unknown"
