# The Python module `centibug` (pybind11) for Debian's /usr/bin/python3: being built (issue 13).
