"""Code generation: build (sympy) -> render (jinja2, str) -> write (file), kept apart.

One entry point, :func:`generate_all`, renders every generated module and adds the header that
names its template, its schematization and the command that regenerates it.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from derive.elements import ElementFunction, element_functions
from derive.schematizations import SCHEMATIZATIONS, Schematization

TEMPLATES = {"numpy": "numpy_elements.py.j2", "casadi": "casadi_elements.py.j2"}
REGISTRY_TEMPLATE = "registry.py.j2"
REGENERATE = "floatroad-sim derive"


#: Plain arithmetic printer: the element expressions are polynomials, so the same text is valid
#: for NumPy arrays and CasADi SX alike.
_PRINTER = PythonCodePrinter({"fully_qualified_modules": False, "standard": "python3"})


@dataclass(frozen=True)
class RenderedFunction:
    """Template context of one function: CSE assignments and non-zero entries as code."""

    name: str
    summary: str
    arguments: tuple[str, ...]
    rows: tuple[str, ...]
    columns: tuple[str, ...]
    shape: tuple[int, int]
    assignments: tuple[tuple[str, str], ...]
    entries: tuple[tuple[int, int, str], ...]


def _render_function(fn: ElementFunction) -> RenderedFunction:
    flat = list(fn.matrix)
    replacements, reduced = sp.cse(flat, symbols=sp.numbered_symbols("x"), order="canonical")
    n_rows, n_cols = fn.matrix.shape
    entries = tuple((k // n_cols, k % n_cols, _PRINTER.doprint(e))
                    for k, e in enumerate(reduced) if e != 0)
    return RenderedFunction(
        fn.name, fn.summary, tuple(str(a) for a in fn.arguments), fn.rows, fn.columns,
        (n_rows, n_cols), tuple((str(v), _PRINTER.doprint(e)) for v, e in replacements), entries)


def _environment() -> jinja2.Environment:
    loader = jinja2.FunctionLoader(
        lambda name: resources.files("templates").joinpath(name).read_text(encoding="utf-8"))
    return jinja2.Environment(loader=loader, keep_trailing_newline=True, trim_blocks=True,
                              lstrip_blocks=True, undefined=jinja2.StrictUndefined)


def _header(template: str, schematization: str | None, command: str) -> str:
    what = f"schematization {schematization!r}" if schematization else "all schematizations"
    return (f"# GENERATED FILE - DO NOT EDIT.\n# Template: templates/{template} ({what}).\n"
            f"# Regenerate with: {command}\n")


def render_module(schematization: Schematization, backend: str) -> str:
    """Render the ``backend`` ("numpy" or "casadi") module of one schematization to text."""
    template = TEMPLATES[backend]
    functions = [_render_function(f) for f in element_functions(schematization)]
    text = _environment().get_template(template).render(
        schematization=schematization, functions=functions)
    command = f"{REGENERATE} --schematization {schematization.name}"
    return _header(template, schematization.name, command) + text


def render_registry(names: list[str]) -> str:
    """Render ``generated/__init__.py``: the list of generated schematizations."""
    text = _environment().get_template(REGISTRY_TEMPLATE).render(
        schematizations=[SCHEMATIZATIONS[n] for n in names])
    return _header(REGISTRY_TEMPLATE, None, REGENERATE) + text


def module_name(schematization: str, backend: str) -> str:
    return f"{schematization}_{backend}.py"


def default_output_dir() -> Path:
    return Path(str(resources.files("generated")))


def render_all(names: list[str] | None = None) -> dict[str, str]:
    """All generated files as {file name: text}; the registry always lists every schematization."""
    names = sorted(SCHEMATIZATIONS) if names is None else names
    files = {module_name(n, b): render_module(SCHEMATIZATIONS[n], b)
             for n in names for b in TEMPLATES}
    files["__init__.py"] = render_registry(sorted(SCHEMATIZATIONS))
    return files


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` via a temporary file and rename (never half-written)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def generate_all(out_dir: Path | None = None, names: list[str] | None = None) -> list[Path]:
    """Render and write the generated modules; return the paths written."""
    out_dir = default_output_dir() if out_dir is None else Path(out_dir)
    written = []
    for name, text in render_all(names).items():
        write_atomic(out_dir / name, text)
        written.append(out_dir / name)
    return written


def stale_files(out_dir: Path | None = None, names: list[str] | None = None) -> list[str]:
    """Files in ``out_dir`` whose content differs from a fresh rendering (or that are missing)."""
    out_dir = default_output_dir() if out_dir is None else Path(out_dir)
    stale = []
    for name, text in render_all(names).items():
        path = out_dir / name
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            stale.append(str(path))
    return stale
