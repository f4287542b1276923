"""The package surface: exports, version, docstrings, and the type stub in step with the
extension."""

import ast
import pathlib

import dynbody
from dynbody import _core


def test_all_is_complete_and_importable():
    for name in dynbody.__all__:
        assert hasattr(dynbody, name), name
    public_core = {n for n in dir(_core) if not n.startswith("_")} | {"__version__"}
    assert public_core <= set(dynbody.__all__)


def test_version():
    assert dynbody.__version__ == _core.__version__ != ""


def test_every_public_callable_is_documented():
    for name in dynbody.__all__:
        obj = getattr(dynbody, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 30, name
    for method in ["add_frame", "remove_frame", "reparent", "set_state", "state", "relative_state"]:
        assert getattr(dynbody.FrameTree, method).__doc__, method
    # The conventions are stated where they are used.
    assert "left transformation quaternion" in dynbody.FrameTree.__doc__
    assert "cos θ/2, −sin θ/2·u" in dynbody.FrameTree.__doc__
    assert "T_k(θ3)·T_j(θ2)·T_i(θ1)" in dynbody.matrix_from_euler.__doc__
    assert "in B's axes" in dynbody.FrameState.__doc__


def test_type_stub_lists_exactly_the_extension_names():
    stub = pathlib.Path(_core.__file__).with_name("_core.pyi")
    tree = ast.parse(stub.read_text(encoding="utf-8"))
    stubbed = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            stubbed.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            stubbed.add(node.target.id)
    stubbed -= {"ArrayLike", "Vec"}
    public_core = {n for n in dir(_core) if not n.startswith("_")} | {"__version__"}
    assert stubbed == public_core
