"""The suite's scene files (tests/scenes/*.toml), read as text: tests fill
their placeholders (OUT, PARTICLES, ...) or derive bad variants from them."""

from pathlib import Path

HERE = Path(__file__).resolve().parent / "scenes"


def scene_text(name: str) -> str:
    return (HERE / f"{name}.toml").read_text(encoding="utf-8")
