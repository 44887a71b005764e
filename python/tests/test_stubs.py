"""The type stubs (pantosim/_pantosim.pyi) name everything the extension exports."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import pantosim
from pantosim import _pantosim

STUB = Path(pantosim.__file__).with_name("_pantosim.pyi")


def stub_names() -> tuple[set[str], dict[str, set[str]]]:
    tree = ast.parse(STUB.read_text())
    top: set[str] = set()
    members: dict[str, set[str]] = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            top.add(node.name)
            members[node.name] = {
                n.target.id if isinstance(n, ast.AnnAssign) else n.name
                for n in node.body
                if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)
                or isinstance(n, ast.FunctionDef)
            }
        elif isinstance(node, ast.FunctionDef):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            top.add(node.target.id)
    return top, members


def test_stub_covers_the_module() -> None:
    top, members = stub_names()
    exported = {n for n in dir(_pantosim) if not n.startswith("__")}
    assert exported - top == set(), "missing from _pantosim.pyi"
    for name in exported:
        obj = getattr(_pantosim, name)
        if not inspect.isclass(obj) or issubclass(obj, BaseException) or name.endswith("List"):
            continue
        public = {m for m in vars(obj) if not m.startswith("_")}
        assert public - members[name] == set(), f"{name} members missing from _pantosim.pyi"
