# SPDX-License-Identifier: MIT
# The type stub covers the module: every public name and every public member of every class is
# declared in cspace/__init__.pyi (so an editor completes it), and the stub declares nothing the
# module lacks; everything public has a docstring.
import ast
import inspect
import pathlib

import cspace
from cspace import _cspace


def stub_tree() -> ast.Module:
    return ast.parse(pathlib.Path(cspace.__file__).with_name("__init__.pyi").read_text())


def declared(body: list[ast.stmt]) -> set[str]:
    names = set()
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return names


def public(names) -> set[str]:
    return {n for n in names if not n.startswith("_")}


def test_every_public_name_is_in_the_stub_and_back():
    tree = stub_tree()
    in_stub = public(declared(tree.body))
    in_module = public(dir(_cspace))
    assert in_module - in_stub == set()
    assert in_stub - in_module - {"Error", "ParseError", "InvalidArgument", "InternalError"} <= set(), in_stub - in_module


def test_every_class_member_is_in_the_stub():
    classes = {node.name: node for node in stub_tree().body if isinstance(node, ast.ClassDef)}
    missing = {}
    for name, node in classes.items():
        if name.startswith("_"):
            continue  # the stub's own helpers
        cls = getattr(_cspace, name)
        if not inspect.isclass(cls) or issubclass(cls, BaseException):
            continue
        members = public(vars(cls)) - {"name", "value"}  # an enum's own members are its values
        if hasattr(cls, "__members__"):
            members -= set(cls.__members__)
            members -= {"name", "value"}
        gaps = members - declared(node.body) - public(vars(object))
        if hasattr(cls, "__members__"):
            gaps -= declared(node.body)
        if gaps:
            missing[name] = sorted(gaps)
    assert missing == {}


def test_everything_public_has_a_docstring():
    undocumented = []
    for name in public(dir(_cspace)):
        value = getattr(_cspace, name)
        if (inspect.isclass(value) or callable(value)) and not (getattr(value, "__doc__", None) or "").strip():
            undocumented.append(name)
        if inspect.isclass(value) and not issubclass(value, BaseException):
            for member, attribute in vars(value).items():
                if member.startswith("_") or not (callable(attribute) or isinstance(attribute, property)):
                    continue
                if hasattr(value, "__members__") and member in ("name", "value"):
                    continue  # pybind11's own enum properties
                if not (getattr(attribute, "__doc__", None) or "").strip():
                    undocumented.append(f"{name}.{member}")
    assert undocumented == []
