"""The cascade trainer: opencv_traincascade's loop (HAAR, GAB) with detector-faithful bootstrapping.

Owns: the stage loop (refill positives through the cascade so far, mine hard negatives, boost a stage,
save it), resuming from ``OUT.stages/`` (one ``stage_NN.xml`` per finished stage plus ``params.json``),
the stopping rules (stage count, acceptance-ratio break, traincascade's required leaf false-alarm rate
``max_false_alarm ** stages / max_depth``, exhausted positives, or fewer than half the wanted
negatives found within ``max_neg_windows`` scanned windows), the per-stage
``train_stage_done`` log line and the terminal progress line, and writing the final XML with
``stageParams``/``featureParams`` recorded and features renumbered to those used.
Must not: evaluate detection quality (``train.evaluate``) or depend on the daemon.

Differences from traincascade, on purpose:
- Positives whose sigma over the normrect is <= 10 are reported and left out: the detector's
  variance gate rejects such windows, so they can never be found.
- Negatives come from a scan like ``detectMultiScale``'s (see ``NegativeSampler``), only windows the
  cascade so far accepts, and never windows the variance gate rejects. The acceptance ratio is the
  share of scanned windows the cascade accepted (an estimate of its false-alarm rate per window).
- Every random choice of stage ``i`` is drawn from ``numpy.random.default_rng([seed, i])``, so a
  resumed run trains exactly the stages an uninterrupted run would have.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import IO, Any

import numpy as np
from numpy.typing import NDArray

from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import get_logger
from gesture_daemon.train.boost import BoostParams, StageModel, bin_features, train_stage
from gesture_daemon.train.features import FeatureMode, FeaturePool, sample_integrals
from gesture_daemon.train.samples import NegativeSampler, load_positives, read_bg_list
from gesture_daemon.vision.cascades.model import (
    Cascade,
    CascadeError,
    CascadeEvaluator,
    Stage,
    TreeNode,
    WeakClassifier,
    load_cascade,
    save_cascade,
)

__all__ = ["FLAT_SIGMA", "StageReport", "TrainParams", "TrainResult", "stages_dir", "train_cascade"]

FLAT_SIGMA = 10.0
"""Windows with sigma <= this over the normrect are rejected by the detector's variance gate."""

_log = get_logger("train")


@dataclass(frozen=True)
class TrainParams:
    """Every training parameter, with opencv_traincascade's meaning (``-numPos`` etc.)."""

    width: int = 20
    height: int = 20
    num_pos: int | None = None  # None: 90% of the usable positives
    num_neg: int = 1000
    num_stages: int = 20
    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.5
    weight_trim: float = 0.95
    max_weak: int = 100
    max_depth: int = 1
    mode: str = "BASIC"
    acceptance_break: float = -1.0
    seed: int = 0
    workers: int = 1
    feature_fraction: float = 0.1
    max_neg_windows: int = 50_000_000

    def validate(self) -> None:
        problems = []
        if self.width < 3 or self.height < 3:
            problems.append("--width/--height must be at least 3")
        if self.num_pos is not None and self.num_pos < 1:
            problems.append("--num-pos must be at least 1")
        if self.num_neg < 1:
            problems.append("--num-neg must be at least 1")
        if self.num_stages < 1:
            problems.append("--stages must be at least 1")
        if not 0 < self.min_hit_rate <= 1:
            problems.append("--min-hit-rate must be in (0, 1]")
        if not 0 < self.max_false_alarm < 1:
            problems.append("--max-false-alarm must be in (0, 1)")
        if not 0 <= self.weight_trim <= 1:
            problems.append("--weight-trim must be in [0, 1]")
        if self.max_weak < 1:
            problems.append("--max-weak must be at least 1")
        if not 1 <= self.max_depth <= 8:
            problems.append("--max-depth must be 1..8")
        if self.mode not in ("BASIC", "CORE", "ALL"):
            problems.append("--mode must be BASIC, CORE or ALL")
        if self.workers < 1:
            problems.append("--workers must be at least 1")
        if not 0 < self.feature_fraction <= 1:
            problems.append("--feature-fraction must be in (0, 1]")
        if self.max_neg_windows < 1:
            problems.append("--max-neg-windows must be at least 1")
        if problems:
            raise UserInputError("; ".join(problems))

    def model_key(self) -> dict[str, Any]:
        """The parameters a resumed run must share with the run that wrote the saved stages."""
        keep = [
            "width",
            "height",
            "num_pos",
            "num_neg",
            "min_hit_rate",
            "max_false_alarm",
            "weight_trim",
            "max_weak",
            "max_depth",
            "mode",
            "seed",
            "feature_fraction",
            "max_neg_windows",
        ]
        d = asdict(self)
        return {k: d[k] for k in keep}


@dataclass(frozen=True)
class StageReport:
    """What one stage did; also the fields of the ``train_stage_done`` log event."""

    stage: int
    hit_rate: float
    false_alarm: float
    weak_count: int
    acceptance_ratio: float
    seconds: float
    num_pos: int
    num_neg: int
    pos_consumed: int
    neg_consumed: int


@dataclass
class TrainResult:
    """The trained cascade, the stages' reports (this run only), and why training stopped."""

    cascade: Cascade
    reports: list[StageReport]
    stop_reason: str
    resumed_stages: int
    flat_positives: list[str] = field(default_factory=list)
    skipped_boxes: list[str] = field(default_factory=list)


def stages_dir(out: Path) -> Path:
    """Where finished stages of a training run to ``out`` are kept (``OUT.stages/``)."""
    return out.with_name(out.name + ".stages")


def _stage_params(p: TrainParams) -> dict[str, str]:
    return {
        "boostType": "GAB",
        "minHitRate": repr(p.min_hit_rate),
        "maxFalseAlarm": repr(p.max_false_alarm),
        "weightTrimRate": repr(p.weight_trim),
        "maxDepth": str(p.max_depth),
        "maxWeakCount": str(p.max_weak),
    }


def _feature_params(p: TrainParams) -> dict[str, str]:
    return {"maxCatCount": "0", "featSize": "1", "mode": p.mode}


def _build_cascade(stages: Sequence[Stage], pool: FeaturePool, params: TrainParams) -> Cascade:
    """A cascade from stages whose nodes hold pool indices, features renumbered ascending."""
    used = sorted({n.feature for s in stages for w in s.weak for n in w.nodes})
    remap = {f: i for i, f in enumerate(used)}
    out_stages = [
        Stage(
            s.threshold,
            tuple(
                WeakClassifier(
                    tuple(TreeNode(n.left, n.right, remap[n.feature], n.threshold) for n in w.nodes), w.leaves
                )
                for w in s.weak
            ),
        )
        for s in stages
    ]
    c = Cascade(
        params.width,
        params.height,
        out_stages,
        [pool.haar_feature(f) for f in used],
        _stage_params(params),
        _feature_params(params),
    )
    c.validate()
    return c


def _to_pool_stages(cascade: Cascade, pool: FeaturePool, source: Path) -> list[Stage]:
    ids: list[int] = []
    for feat in cascade.features:
        idx = pool.index_of(feat)
        if idx is None:
            raise UserInputError(f"{source}: holds a feature this --mode/--width/--height cannot produce")
        ids.append(idx)
    return [
        Stage(
            s.threshold,
            tuple(
                WeakClassifier(
                    tuple(TreeNode(n.left, n.right, ids[n.feature], n.threshold) for n in w.nodes), w.leaves
                )
                for w in s.weak
            ),
        )
        for s in cascade.stages
    ]


def _stage_from_model(model: StageModel) -> Stage:
    return Stage(model.threshold, tuple(t.to_weak(lambda f: f) for t in model.trees))


class _Progress:
    """A one-line progress display, only when the stream is a terminal."""

    def __init__(self, stream: IO[str] | None, total: int) -> None:
        self.stream = stream if stream is not None and _isatty(stream) else None
        self.total = total

    def show(self, text: str) -> None:
        if self.stream is not None:
            self.stream.write("\r\x1b[2K" + text)
            self.stream.flush()

    def done(self) -> None:
        if self.stream is not None:
            self.stream.write("\r\x1b[2K")
            self.stream.flush()


def _isatty(stream: IO[str]) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def _resume(sdir: Path, params: TrainParams, pool: FeaturePool) -> tuple[list[Stage], dict[str, Any] | None]:
    meta_path = sdir / "params.json"
    if not meta_path.is_file():
        return [], None
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise UserInputError(f"{meta_path}: unreadable ({err}); delete {sdir} to start over") from None
    saved = meta.get("params", {})
    mine = params.model_key()
    diff = sorted(k for k in mine if saved.get(k) != mine[k])
    if diff:
        raise UserInputError(
            f"{sdir} was trained with different {', '.join(diff)}; use the same values or delete it to start over"
        )
    files = sorted(sdir.glob("stage_*.xml"))
    stages: list[Stage] = []
    for f in reversed(files):
        try:
            c = load_cascade(f)
        except CascadeError:
            continue
        stages = _to_pool_stages(c, pool, f)
        break
    return stages, meta


def train_cascade(
    info_paths: Sequence[str | os.PathLike[str]],
    bg_path: str | os.PathLike[str],
    out: str | os.PathLike[str],
    params: TrainParams,
    *,
    progress_stream: IO[str] | None = None,
    stop_after: int | None = None,
    on_stage: Callable[[StageReport], None] | None = None,
) -> TrainResult:
    """Train (or resume training) a cascade and write it to ``out``.

    ``stop_after`` ends the run after that many stages of this run (for tests and time-boxed runs);
    the saved stages let a later call continue.
    """
    params.validate()
    out_path = Path(out)
    for info in info_paths:
        if not Path(info).is_file():
            raise UserInputError(f"{info}: no such info file")
    if not Path(bg_path).is_file():
        raise UserInputError(f"{bg_path}: no such background list")
    mode = FeatureMode(params.mode)
    pool = FeaturePool(params.width, params.height, mode)
    log = _log.bind(out=str(out_path))

    pos = load_positives(info_paths, params.width, params.height)
    if pos.skipped_boxes:
        log.warning("train_boxes_skipped", count=len(pos.skipped_boxes), first=pos.skipped_boxes[:5])
    if pos.windows.shape[0] == 0:
        raise UserInputError("no positive samples: the info files list no usable boxes")
    psi = sample_integrals(pos.windows, tilted=False)
    flat = ~psi.gate_ok  # sigma <= 10: the detector's variance gate rejects these windows
    flat_sources = [s for s, f in zip(pos.sources, flat, strict=True) if f]
    if flat_sources:
        log.warning(
            "train_flat_positives",
            count=len(flat_sources),
            sigma_max=FLAT_SIGMA,
            first=flat_sources[:5],
            reason="the detector's variance gate rejects windows this flat; left out",
        )
    usable = pos.windows[~flat]
    if usable.shape[0] == 0:
        raise UserInputError("every positive is too flat (sigma <= 10) for the detector's variance gate")
    num_pos = params.num_pos if params.num_pos is not None else max(1, int(0.9 * usable.shape[0]))
    sampler = NegativeSampler(read_bg_list(bg_path), params.width, params.height)
    boost = BoostParams(
        min_hit_rate=params.min_hit_rate,
        max_false_alarm=params.max_false_alarm,
        weight_trim=params.weight_trim,
        max_weak=params.max_weak,
        max_depth=params.max_depth,
        feature_fraction=params.feature_fraction,
        workers=params.workers,
    )

    sdir = stages_dir(out_path)
    stages, meta = _resume(sdir, params, pool)
    stages = stages[: params.num_stages]
    resumed = len(stages)
    sdir.mkdir(parents=True, exist_ok=True)
    if meta is None:
        (sdir / "params.json").write_text(json.dumps({"params": params.model_key()}, indent=1))
    log.info(
        "train_started",
        positives=int(usable.shape[0]),
        flat_positives=len(flat_sources),
        num_pos=num_pos,
        num_neg=params.num_neg,
        backgrounds=sampler.n_images,
        features=len(pool),
        mode=params.mode,
        resumed_stages=resumed,
        stages_dir=str(sdir),
    )
    progress = _Progress(progress_stream if progress_stream is not None else sys.stderr, params.num_stages)
    reports: list[StageReport] = []
    stop_reason = "num_stages"
    required_leaf_fa = params.max_false_alarm**params.num_stages / params.max_depth  # traincascade's rule
    try:
        for si_ in range(resumed, params.num_stages):
            if stop_after is not None and len(reports) >= stop_after:
                stop_reason = "stop_after"
                break
            t0 = time.monotonic()
            rng = np.random.default_rng([params.seed, si_])
            evaluator = CascadeEvaluator(_build_cascade(stages, pool, params)) if stages else None
            progress.show(f"stage {si_ + 1}/{params.num_stages}: positives")
            if evaluator is not None:
                ok = evaluator.evaluate(usable)[0]
            else:
                ok = np.ones(usable.shape[0], dtype=bool)
            idx = np.flatnonzero(ok)
            if idx.size < num_pos:
                log.warning("train_positives_short", stage=si_, available=int(idx.size), wanted=num_pos)
            idx = idx[:num_pos]
            if idx.size == 0:
                stop_reason = "positives_exhausted"
                break
            pos_consumed = int(idx[-1]) + 1 if idx.size else int(usable.shape[0])
            n_pos = int(idx.size)
            target = max(1, round(params.num_neg * n_pos / num_pos))
            progress.show(f"stage {si_ + 1}/{params.num_stages}: mining {target} negatives")
            batch = sampler.sample(evaluator, target, rng, max_windows=params.max_neg_windows)
            ratio = batch.acceptance_ratio
            if params.acceptance_break >= 0 and ratio <= params.acceptance_break:
                stop_reason = "acceptance_break"
                log.info(
                    "train_acceptance_break", stage=si_, acceptance_ratio=ratio, value=params.acceptance_break
                )
                break
            if stages and ratio <= required_leaf_fa:
                stop_reason = "required_leaf_false_alarm"
                log.info(
                    "train_required_false_alarm_reached",
                    stage=si_,
                    acceptance_ratio=ratio,
                    value=required_leaf_fa,
                )
                break
            n_neg = int(batch.windows.shape[0])
            if batch.exhausted and n_neg < max(1, target // 2):
                stop_reason = "negatives_exhausted"
                log.warning(
                    "train_negatives_exhausted",
                    stage=si_,
                    found=n_neg,
                    wanted=target,
                    windows_scanned=batch.consumed,
                    acceptance_ratio=ratio,
                )
                break
            samples: NDArray[np.uint8] = np.concatenate([usable[idx], batch.windows])
            sint = sample_integrals(samples, tilted=pool.tilted_needed)
            progress.show(f"stage {si_ + 1}/{params.num_stages}: binning {len(pool)} features")
            bf = bin_features(pool, sint, params.workers)

            def on_tree(k: int, hr: float, fa: float, _s: int = si_) -> None:
                progress.show(f"stage {_s + 1}/{params.num_stages}: weak {k} HR {hr:.4f} FA {fa:.4f}")

            model = train_stage(pool, sint, n_pos, boost, rng, bf=bf, on_tree=on_tree)
            del bf
            stages.append(_stage_from_model(model))
            cascade = _build_cascade(stages, pool, params)
            save_cascade(cascade, sdir / f"stage_{si_:02d}.xml")
            rep = StageReport(
                stage=si_,
                hit_rate=model.hit_rate,
                false_alarm=model.false_alarm,
                weak_count=len(model.trees),
                acceptance_ratio=ratio,
                seconds=round(time.monotonic() - t0, 3),
                num_pos=n_pos,
                num_neg=n_neg,
                pos_consumed=pos_consumed,
                neg_consumed=batch.consumed,
            )
            reports.append(rep)
            progress.done()
            log.info("train_stage_done", **asdict(rep))
            if on_stage is not None:
                on_stage(rep)
    finally:
        progress.done()
    if not stages:
        raise UserInputError(f"training stopped before the first stage ({stop_reason})")
    cascade = _build_cascade(stages, pool, params)
    save_cascade(cascade, out_path)
    log.info(
        "train_finished",
        stages=len(stages),
        weak_total=sum(len(s.weak) for s in stages),
        stop_reason=stop_reason,
        path=str(out_path),
    )
    return TrainResult(cascade, reports, stop_reason, resumed, flat_sources, pos.skipped_boxes)


def expected_features(width: int, height: int, mode: str) -> int:
    """How many features the pool holds (78,460 for 20x20 BASIC)."""
    return len(FeaturePool(width, height, FeatureMode(mode)))
