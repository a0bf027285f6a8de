"""The package itself: stubs that cover the module, docstrings, and installing it."""

import ast
import inspect
import os
import pathlib
import subprocess
import sys

import stereotrack
import stereotrack._stereotrack as core

PACKAGE = pathlib.Path(stereotrack.__file__).parent
REPO = pathlib.Path(__file__).resolve().parents[2]


def public_names():
    return sorted(n for n in dir(core) if not n.startswith("_"))


def test_stubs_name_everything_the_module_has():
    stub = PACKAGE / "__init__.pyi"
    tree = ast.parse(stub.read_text())
    named = {node.name for node in tree.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    missing = [n for n in public_names() if n not in named]
    assert not missing, f"not in {stub}: {missing}"
    tracker = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "PenTracker")
    methods = {n.name for n in tracker.body if isinstance(n, ast.FunctionDef)}
    assert {"__init__", "process", "process_many", "reset"} <= methods


def test_every_function_and_class_says_what_it_does():
    for name in public_names():
        value = getattr(core, name)
        doc = inspect.getdoc(value) or ""
        if inspect.isclass(value):
            assert doc.strip(), f"{name} has no docstring"
        else:
            # pybind11 puts the signature first; the text follows it.
            assert len(doc.strip().splitlines()) > 1, f"{name} has no docstring"


def test_every_binding_is_called_by_a_test():
    """Every public name of the module, and every method and field of its classes, appears in
    the tests or the examples (a binding nobody calls is a binding nobody checked)."""
    import re
    text = "\n".join(p.read_text() for folder in (REPO / "python" / "tests",
                                                   REPO / "examples" / "python")
                     for p in folder.glob("*.py"))
    missing = [n for n in public_names() if not re.search(rf"\b{n}\b", text)]
    for name in public_names():
        cls = getattr(core, name)
        if inspect.isclass(cls) and not issubclass(cls, BaseException):
            missing += [f"{name}.{a}" for a in cls.__dict__
                        if not a.startswith("_") and not re.search(rf"\.{a}\b", text)]
    assert not missing, f"not called by any test: {missing}"


def test_installs_into_a_venv_that_sees_the_system_packages(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip",
                    str(venv)], check=True)
    python = venv / "bin" / "python"
    build_python = PACKAGE.parent
    subprocess.run([str(REPO / "scripts" / "install-python"), str(build_python), str(python)],
                   check=True, capture_output=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([str(python), "-c",
                           "import stereotrack, numpy; print(stereotrack.__file__)"],
                          env=env, capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert str(venv) in done.stdout


def test_refuses_a_python_that_does_not_see_numpy_and_installs_nothing(tmp_path):
    venv = tmp_path / "bare"  # no system site-packages: as a pyenv or conda Python would be
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([str(REPO / "scripts" / "install-python"), str(PACKAGE.parent),
                           str(python)], env=env, capture_output=True, text=True)
    assert done.returncode == 1
    assert "does not see numpy and cv2" in done.stderr
    assert "/usr/bin/python3 -m venv --system-site-packages" in done.stderr
    assert not list(venv.glob("lib/python*/site-packages/stereotrack"))
