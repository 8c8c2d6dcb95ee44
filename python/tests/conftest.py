"""pytest setup: the module from the build tree (CENTIBUG_BUILD_DIR, default ../build) unless
`import centibug` already works (the .pth file scripts/setup.sh installs)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, "..", ".."))
BUILD_PYTHON = os.path.join(os.environ.get("CENTIBUG_BUILD_DIR", os.path.join(SOURCE_DIR, "build")),
                            "python")
if os.path.isdir(BUILD_PYTHON):
    sys.path.insert(0, BUILD_PYTHON)
os.environ.setdefault("CENTIBUG_DATA", os.path.join(SOURCE_DIR, "..", "shared", "data"))
