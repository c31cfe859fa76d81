"""A module a script needs, or one line naming it and its Debian package and exit status 2."""
import importlib
import os
import sys

# The Debian package of each third-party module the scripts use (scripts/setup.sh installs them).
DEBIAN_PACKAGES = {
    "h5py": "python3-h5py",
    "matplotlib": "python3-matplotlib",
    "numpy": "python3-numpy",
    "torch": "python3-torch",
}


def require(module):
    """Imports `module`; when this interpreter lacks it, says so on one line and exits 2."""
    try:
        return importlib.import_module(module)
    except ImportError:
        script = os.path.basename(sys.argv[0]) or "python"
        package = DEBIAN_PACKAGES.get(module.split(".")[0], "the package that provides it")
        print(f"{script}: error: {sys.executable} has no module '{module}' (Debian: apt-get "
              f"install {package}; or set ILPO_PYTHON to an interpreter that has it)",
              file=sys.stderr)
        sys.exit(2)
