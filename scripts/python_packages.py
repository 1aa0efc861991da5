"""The packages beyond Python's standard library that evocpg's scripts import, checked in one place.

Each script imports them through require() (or pyplot()), so that a python3 that cannot import
one (another interpreter than Debian's /usr/bin/python3, a virtual environment, python3 -S)
ends the script with exit status 1 and one line naming the package and the Debian package
that installs it, instead of a traceback.
"""
import importlib
import os
import sys

# The interpreter Debian's python3-* packages install for, and the scripts' #! line.
SYSTEM_PYTHON = "/usr/bin/python3"
# What Debian calls the package that installs each import name for /usr/bin/python3.
DEBIAN_PACKAGES = {
    "matplotlib": "python3-matplotlib",
    "numpy": "python3-numpy",
    "PIL": "python3-pil",
}


def require(module):
    """The module, imported; exits with one line when it, or a package it needs, is missing."""
    try:
        return importlib.import_module(module)
    except ImportError as error:
        missing = (error.name or module).split(".")[0]
        package = DEBIAN_PACKAGES.get(missing, "python3-" + missing.lower())
        reason = " ".join(str(error).split())
        script = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "python3"
        advice = f"install Debian's {package} (apt-get install {package})"
        if os.path.realpath(sys.executable) != os.path.realpath(SYSTEM_PYTHON):
            advice += (f" and run the script with {SYSTEM_PYTHON}, whose packages those are, "
                       f"or install {missing} into this python3")
        sys.exit(f"{script}: {sys.executable} cannot import {missing} ({reason}): {advice}")


def pyplot():
    """matplotlib.pyplot drawing into files only (Agg): no display is needed or assumed."""
    require("matplotlib").use("Agg")
    return require("matplotlib.pyplot")
