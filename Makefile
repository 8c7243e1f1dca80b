# The two commands of the set-up contract:
#   make demo   compile the thesis gallery and render it into out/gallery/
#   make test   run the whole test suite
# Each installs what it needs, idempotently: Python packages into .venv, POV-Ray from
# Debian's packages; `make test` also the Khronos glTF-Validator (npm) and the real
# consumers the tests use: PrusaSlicer, OpenSCAD and Chromium (Debian), three.js and
# playwright-core (npm), Blender as a Python module (bpy, in .venv-blender).

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
BLENDER_VENV := .venv-blender
OUT    := out

.PHONY: demo test bench setup povray c-compiler test-tools blender clean

# Used only when a tool is missing, so the package lists are always refreshed first.
APT_INSTALL = SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	$$SUDO apt-get update -qq && \
	DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq

setup: $(STAMP) povray

test-tools: node_modules/.installed blender
	@command -v prusa-slicer >/dev/null 2>&1 && command -v openscad >/dev/null 2>&1 && \
	  command -v chromium >/dev/null 2>&1 || { \
	  echo "installing PrusaSlicer, OpenSCAD and Chromium (Debian packages)"; \
	  $(APT_INSTALL) prusa-slicer openscad chromium >/dev/null; }

node_modules/.installed: package.json
	@command -v npm >/dev/null 2>&1 || { echo "installing Node.js and npm"; $(APT_INSTALL) nodejs npm >/dev/null; }
	npm install --no-audit --no-fund --silent
	touch $@

# bpy (the `blender` extra's pin) in a venv of its own; see pyproject.toml.
blender: $(BLENDER_VENV)/.installed

$(BLENDER_VENV)/.installed: pyproject.toml
	test -x $(BLENDER_VENV)/bin/python || $(PYTHON) -m venv $(BLENDER_VENV)
	$(BLENDER_VENV)/bin/pip install --quiet "$$(sed -n 's/^blender = \["\(bpy==[^"]*\)"\]/\1/p' pyproject.toml)"
	touch $@

# The literal path's compiled core (compiler/_scan.c, backends/_sdl_rows.c) needs a C
# compiler and Python's headers: installed from Debian's packages when missing.
c-compiler:
	@command -v cc >/dev/null 2>&1 && $(PYTHON) -c "import os, sys, sysconfig; \
	  sys.exit(not os.path.exists(os.path.join(sysconfig.get_paths()['include'], 'Python.h')))" || { \
	  echo "installing a C compiler and Python's headers (Debian gcc, python3-dev)"; \
	  $(APT_INSTALL) gcc python3-dev >/dev/null; }

# The C sources too: an editable install builds the literal path's compiled core in place.
$(STAMP): pyproject.toml $(wildcard compiler/*.c backends/*.c) | c-compiler
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test,cluster]'
	touch $(STAMP)

povray:
	@command -v povray >/dev/null 2>&1 || { \
	  echo "installing POV-Ray (Debian package povray)"; \
	  $(APT_INSTALL) povray >/dev/null; }
	@povray --version 2>&1 | grep -m1 '^POV-Ray'

demo: setup
	$(PY) tools/demo.py --out $(OUT)/gallery

# Two xdist workers (the machine's two cores); tests sharing a module's set-up stay on one
# worker (tests/conftest.py).
test: setup test-tools
	$(PY) -m pytest -q -n 2 --dist loadgroup

bench: setup
	$(PY) bench/run.py

clean:
	rm -rf $(OUT) .pytest_cache node_modules
