# gesture-daemon: the two commands a new user needs are `make run` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
HANDS  ?= ../shared/data/hands-real
# pytest processes (pytest-xdist): `auto` is one per core; the end-to-end flights run in lockstep,
# so what they assert does not depend on how many share the machine.
TEST_WORKERS ?= auto

.PHONY: run test lint typecheck pytest bench cascades models install uninstall clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

# MediaPipe's hand models (Apache-2.0), from the pinned mediapipe wheel into ~/.cache/gesture-daemon/models,
# checked by SHA-256; nothing is downloaded when they are already there and intact.
models: $(STAMP)
	$(BIN)/gesture-daemon fetch-models

# make run DRONE=tello: the same demo on the simulated Tello (config-tello.yaml)
DRONE ?= ardrone2
RUN_CONFIG = $(if $(filter tello,$(DRONE)),config-tello.yaml,config.yaml)

run: $(STAMP) models
	$(BIN)/gesture-daemon run --simulate --lockstep --scenario scenarios/demo.yaml --config $(RUN_CONFIG) --narrate --console --log-file out/demo-log.jsonl

test: $(STAMP) models lint typecheck pytest

lint: $(STAMP)
	$(BIN)/ruff check gesture_daemon tests benchmarks
	$(BIN)/ruff format --check gesture_daemon tests benchmarks

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP) models
	$(BIN)/python -m pytest -q -p no:cacheprovider -n $(TEST_WORKERS) --durations=15

bench: $(STAMP)
	for f in benchmarks/bench_*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

cascades: $(STAMP)
	$(BIN)/python -m gesture_daemon.train.make_cascades --out cascades --hands $(HANDS)
	$(BIN)/python -m gesture_daemon.train.verifier --cascades cascades --hands $(HANDS)

# The systemd service: a venv in $(PREFIX)/opt/gesture-daemon/venv, the unit, the config (kept if changed).
PREFIX ?= /
INSTALL_FLAGS ?=
install: $(STAMP) models
	$(BIN)/gesture-daemon install-service --prefix $(PREFIX) $(INSTALL_FLAGS)

uninstall: $(STAMP) models
	$(BIN)/gesture-daemon install-service --uninstall --prefix $(PREFIX) $(INSTALL_FLAGS)

clean:
	rm -rf $(VENV) build *.egg-info .mypy_cache .ruff_cache .pytest_cache
