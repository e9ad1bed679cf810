"""JSON as granf writes it, everywhere (--json, scene tables' JSON and
manifests, the task cache, checkpoint headers): strict JSON, so a
non-finite float is null, never the NaN or Infinity tokens that strict
parsers reject, and NumPy scalars are plain numbers."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np

__all__ = ["plain", "dumps"]


def plain(obj: Any) -> Any:
    """obj with NumPy scalars and arrays as Python numbers and lists, and
    every non-finite float as None."""
    if isinstance(obj, dict):
        return {k: plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return plain(obj.tolist())
    if isinstance(obj, (np.floating, np.integer, np.bool_)):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def dumps(obj: Any, **kwargs: Any) -> str:
    """json.dumps of plain(obj), refusing anything that would not be strict
    JSON (allow_nan=False)."""
    return json.dumps(plain(obj), allow_nan=False, **kwargs)
