"""A matplotlib figure as the bytes of its format, the same for the same
figure: 300 dpi, no creation date in the SVG or PDF metadata, and the SVG's
element ids from a fixed salt, so a regenerated figure differs from the
committed one only where its content does."""

from __future__ import annotations

import io

__all__ = ["figure_bytes"]

_NO_DATE = {"svg": {"Date": None}, "pdf": {"CreationDate": None, "ModDate": None}}


def figure_bytes(fig, fmt: str) -> bytes:
    import matplotlib
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": "granf"}):
        fig.savefig(buf, format=fmt, dpi=300, metadata=_NO_DATE.get(fmt))
    return buf.getvalue()
