"""Hostile models: containment of every URI, budgets, and what the glTF-Validator calls invalid."""
from hostile import Case, data  # noqa: F401

CASES = [
    Case("model_is_fifo", ["render", "model.gltf", "-o", "out.png"], exit=2,
         stderr=r"^quatview: error: model\.gltf: cannot open: a FIFO\n$",
         setup=lambda root: __import__("os").mkfifo(root / "model.gltf")),
]
