"""A TFLite model on LiteRT, outputs matched by shape.

Owns: loading one ``.tflite`` file into ``ai_edge_litert``'s interpreter (XNNPACK on the CPU) and
running it on one float32 input. Must not: know what the model means. LiteRT's output order can
vary between builds, so callers ask for outputs by shape.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from gesture_daemon.vision.landmarks.models import ModelError


class TfliteModel:
    """One interpreter; not thread-safe (one per worker)."""

    def __init__(self, path: Path, threads: int = 1) -> None:
        try:
            from ai_edge_litert.interpreter import Interpreter
        except ImportError as err:  # pragma: no cover - the package is a dependency
            raise ModelError(f"the LiteRT runtime (ai-edge-litert) is not installed: {err}") from None
        try:
            self._interp: Any = Interpreter(model_path=str(path), num_threads=threads)
            self._interp.allocate_tensors()
        except (ValueError, RuntimeError) as err:
            raise ModelError(f"{path}: LiteRT cannot load it ({err})") from None
        inp = self._interp.get_input_details()[0]
        self.input_index = int(inp["index"])
        self.input_shape = tuple(int(v) for v in inp["shape"])
        details = self._interp.get_output_details()
        self._outputs = [(int(d["index"]), tuple(int(v) for v in d["shape"])) for d in details]
        self.output_names = [str(d["name"]) for d in details]
        self.path = path

    def run(self, tensor: np.ndarray) -> list[np.ndarray]:
        """Run on one input of ``input_shape`` (float32); the outputs in LiteRT's order."""
        if tensor.shape != self.input_shape:
            raise ValueError(f"input shape {tensor.shape}, expected {self.input_shape}")
        self._interp.set_tensor(self.input_index, np.ascontiguousarray(tensor, dtype=np.float32))
        self._interp.invoke()
        return [np.array(self._interp.get_tensor(i)) for i, _ in self._outputs]

    def output_shapes(self) -> list[tuple[int, ...]]:
        """The shape of each output, in LiteRT's order."""
        return [s for _, s in self._outputs]
