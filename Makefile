# graybox: `make demo` and `make test` work from a fresh clone (they set up .venv first).
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.graybox-installed
DEMO_OUT ?= runs/demo

.PHONY: venv test demo lint format bench wheel-check clean

venv: $(STAMP)

# torch 2.13.0 first: it is the CPU wheel this project's machines carry; an unpinned torch
# would download a multi-GB CUDA build. Then graybox (editable) with its pinned pin/casadi,
# then the Pinocchio-on-CasADi extension, compiled once into graybox's cache.
$(STAMP): pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q torch==2.13.0
	$(PY) -m pip install -q -e ".[dev]"
	$(VENV)/bin/graybox build-ext
	touch $(STAMP)

test: venv
	$(VENV)/bin/pytest -q

# The main job on an embedded default: identify the Hopper from 256 simulated transitions.
demo: venv
	$(VENV)/bin/graybox verify urdf/hopper.urdf --contacts toe,heel --n 5
	$(VENV)/bin/graybox sysid models/hopper.toml --n-train 256 --seed 0 --out $(DEMO_OUT) --overwrite

lint: venv
	$(VENV)/bin/ruff check graybox tests benchmarks notebooks
	$(VENV)/bin/ruff format --check graybox tests benchmarks notebooks README.md docs

format: venv
	$(VENV)/bin/ruff format graybox tests benchmarks notebooks README.md docs

# A non-editable install in a fresh virtual environment outside the checkout: the wheel must
# carry the extension's sources, the bundled specs and URDFs (CI runs this).
wheel-check: venv
	@set -e; tmp=$$(mktemp -d); trap 'rm -rf "$$tmp"' EXIT; \
	$(PY) -m pip wheel --no-deps -q . -w "$$tmp/dist"; \
	python3 -m venv "$$tmp/venv"; \
	"$$tmp/venv/bin/pip" install -q torch==2.13.0; \
	"$$tmp/venv/bin/pip" install -q "$$tmp"/dist/graybox-*.whl; \
	cd "$$tmp"; \
	venv/bin/graybox verify hopper --contacts toe,heel --n 3; \
	venv/bin/graybox sysid hopper --models bb,mwb --n-train 32 --n-test 32 --epochs 2 \
	  --no-progress --no-plots --out run; \
	test -f run/report.json && test -f run/identified.urdf && echo "wheel-check: ok"

bench: venv
	$(PY) benchmarks/whitebox.py

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache *.egg-info
