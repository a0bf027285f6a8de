"""Writes the type stubs (__init__.pyi) of the built stereotrack module from the signatures and
docstrings pybind11 gives every function, so that editors complete names and the stubs never
drift from the module. Run by the build after the extension is linked:

    python3 generate_stubs.py OUTPUT.pyi   (with the built package on PYTHONPATH)
"""

import inspect
import re
import sys

import stereotrack._stereotrack as core

MODULE = "stereotrack._stereotrack."


def clean_type(text):
    """pybind11's type text as a stub's: module paths dropped, numpy.ndarray[...] plain."""
    text = text.replace(MODULE, "")
    out, i = "", 0
    while i < len(text):
        if text.startswith("numpy.ndarray[", i):
            out += "numpy.ndarray"
            i += len("numpy.ndarray")
            depth = 0
            while i < len(text):
                depth += {"[": 1, "]": -1}.get(text[i], 0)
                i += 1
                if depth == 0:
                    break
        else:
            out += text[i]
            i += 1
    return re.sub(r"\b(float|int)\[\d+\]", r"\1", out)


def split_args(text):
    """Splits an argument list at the commas outside brackets."""
    parts, depth, current = [], 0, ""
    for c in text:
        if c in "[(":
            depth += 1
        elif c in "])":
            depth -= 1
        if c == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += c
    if current.strip():
        parts.append(current.strip())
    return parts


def stub_signature(line, name):
    """'name(a: int, b: str = 'x') -> float' as a stub's def line (defaults as ...)."""
    match = re.match(r"^\w+\((.*)\)\s*->\s*(.+)$", line.strip())
    if not match:
        return f"def {name}(*args, **kwargs): ..."
    args = []
    for arg in split_args(match.group(1)):
        if arg in ("*", "*args", "**kwargs") or arg.startswith("*"):
            args.append(clean_type(arg))
            continue
        head = arg.split("=", 1)[0].strip()
        args.append(clean_type(head) + (" = ..." if "=" in arg else ""))
    return f"def {name}({', '.join(args)}) -> {clean_type(match.group(2).strip())}: ..."


def signatures(function, name):
    doc = function.__doc__ or ""
    lines = doc.strip().splitlines()
    if lines and lines[0].startswith(name + "(") and "Overloaded function" not in doc:
        return [(stub_signature(lines[0], name), "\n".join(lines[1:]).strip())]
    found = []
    parts = re.split(r"^\d+\. ", doc, flags=re.M)[1:]
    for part in parts:
        part_lines = part.strip().splitlines()
        found.append((stub_signature(part_lines[0], name), "\n".join(part_lines[1:]).strip()))
    return found or [(f"def {name}(*args, **kwargs): ...", doc)]


def docstring(text, indent):
    if not text:
        return ""
    text = text.replace('"""', "'''").replace("\\", "\\\\")
    return f'{indent}    """{text}"""\n'


def emit_function(out, function, name, indent=""):
    sigs = signatures(function, name)
    for sig, doc in sigs:
        if len(sigs) > 1:
            out.append(f"{indent}@overload\n")
        body = docstring(doc, indent)
        if body:
            out.append(f"{indent}{sig[:-5]}:\n{body}")
        else:
            out.append(f"{indent}{sig}\n")


def emit_class(out, cls, name):
    bases = [b.__name__ for b in cls.__bases__ if b.__module__.startswith("stereotrack")]
    if issubclass(cls, BaseException):
        bases = [b.__name__ for b in cls.__bases__]
    out.append(f"class {name}({', '.join(bases)}):\n")
    if cls.__doc__ and not issubclass(cls, BaseException):
        out.append(docstring(cls.__doc__.strip(), ""))
    members = 0
    for attr, value in cls.__dict__.items():
        if attr.startswith("_") and attr not in ("__init__", "__iter__", "__next__", "__len__"):
            continue
        if isinstance(value, property):
            getter = value.fget
            kind = "Any"
            if getter is not None and getter.__doc__:
                match = re.search(r"->\s*(.+)", getter.__doc__.splitlines()[0])
                if match:
                    kind = clean_type(match.group(1).strip())
            out.append(f"    {attr}: {kind}\n")
            members += 1
        elif callable(value):
            if attr == "__init__" and "Initialize self" in (value.__doc__ or ""):
                continue  # no constructor from Python
            static = isinstance(value, staticmethod)
            function = value.__func__ if static else value
            if static:
                out.append("    @staticmethod\n")
            emit_function(out, function, attr, "    ")
            members += 1
    if members == 0:
        out.append("    ...\n")
    out.append("\n")


def main(path):
    out = [
        '"""Type stubs of the stereotrack module (written by python/tools/generate_stubs.py)."""\n\n',
        "from typing import Any, Dict, Iterable, Iterator, List, Optional, Tuple, overload\n\nimport numpy\n\n",
        '__version__: str\n\n',
    ]
    names = sorted(n for n in dir(core) if not n.startswith("_"))
    classes = [n for n in names if inspect.isclass(getattr(core, n))]
    # Exceptions and the classes others derive from first.
    classes.sort(key=lambda n: (not issubclass(getattr(core, n), BaseException), n != "Error"))
    for name in classes:
        emit_class(out, getattr(core, name), name)
    for name in names:
        if name not in classes and callable(getattr(core, name)):
            emit_function(out, getattr(core, name), name)
            out.append("\n")
    with open(path, "w") as f:
        f.write("".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
