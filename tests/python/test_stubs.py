"""The type stubs describe the module as built: every public name and every class member."""

import ast
import inspect
import pathlib

import cndt_octomap as cndt

STUB = pathlib.Path(cndt.__file__).with_name("__init__.pyi")
# Names of the stub that are only there for typing.
TYPING_ONLY = {"ArrayLike", "Points", "Labels", "Matrix4", "Vector3"}


def stub_tree():
    return ast.parse(STUB.read_text())


def top_level_names(tree):
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets)
    return names


def public_module_names():
    return {n for n in dir(cndt) if not n.startswith("_") and not inspect.ismodule(getattr(cndt, n))
            and n not in {"Iterator", "Optional", "Tuple", "np"}} | {"__version__"}


def test_every_public_name_is_in_the_stub_and_nothing_else():
    stub = top_level_names(stub_tree()) - TYPING_ONLY
    assert public_module_names() == stub


def test_every_class_member_is_in_the_stub():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef) or node.name in {"Error", "FileError", "InputError", "MapFormatError"}:
            continue
        stubbed = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        stubbed |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        cls = getattr(cndt, node.name)
        members = {n for n in vars(cls) if not n.startswith("_") and n not in {"name", "value"}}
        if hasattr(cls, "__members__"):  # an enum: its values
            members |= set(cls.__members__)
        for base in cls.__mro__[1:]:
            if base.__module__.startswith("cndt_octomap"):
                members -= set(vars(base))
        missing = members - stubbed
        assert not missing, f"{node.name}: not in the stub: {sorted(missing)}"
