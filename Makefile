# gesture-daemon: the two commands a new user needs are `make run` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
HANDS  ?= ../shared/data/hands-real

.PHONY: run test lint typecheck pytest bench cascades install uninstall clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/gesture-daemon run --simulate --lockstep --scenario scenarios/demo.yaml --config config.yaml --narrate --log-file out/demo-log.jsonl

test: $(STAMP) lint typecheck pytest

lint: $(STAMP)
	$(BIN)/ruff check gesture_daemon tests benchmarks
	$(BIN)/ruff format --check gesture_daemon tests benchmarks

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP)
	$(BIN)/python -m pytest -q -p no:cacheprovider

bench: $(STAMP)
	for f in benchmarks/bench_*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

cascades: $(STAMP)
	$(BIN)/python -m gesture_daemon.train.make_cascades --out cascades --hands $(HANDS)
	$(BIN)/python -m gesture_daemon.train.verifier --cascades cascades --hands $(HANDS)

# The systemd service: a venv in $(PREFIX)/opt/gesture-daemon/venv, the unit, the config (kept if changed).
PREFIX ?= /
INSTALL_FLAGS ?=
install: $(STAMP)
	$(BIN)/gesture-daemon install-service --prefix $(PREFIX) $(INSTALL_FLAGS)

uninstall: $(STAMP)
	$(BIN)/gesture-daemon install-service --uninstall --prefix $(PREFIX) $(INSTALL_FLAGS)

clean:
	rm -rf $(VENV) build *.egg-info .mypy_cache .ruff_cache .pytest_cache
