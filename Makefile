# The two commands of the set-up contract:
#   make demo   compile the thesis gallery and render it into out/gallery/
#   make test   run the whole test suite
# Each installs what it needs, idempotently: Python packages into .venv, POV-Ray from
# Debian's packages.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
OUT    := out

.PHONY: demo test bench setup povray clean

setup: $(STAMP) povray

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

povray:
	@command -v povray >/dev/null 2>&1 || { \
	  echo "installing POV-Ray (Debian package povray)"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq povray >/dev/null; }
	@povray --version 2>&1 | grep -m1 '^POV-Ray'

demo: setup
	$(PY) tools/demo.py --out $(OUT)/gallery

test: setup
	$(PY) -m pytest -q

bench: setup
	$(PY) bench/run.py

clean:
	rm -rf $(OUT) .pytest_cache
