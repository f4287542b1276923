"""What ships inside the package besides the code: the example scenarios, the verification
scenarios and the documentation pages.

They are package data (``dynbody/scenarios/examples/*.toml`` and
``dynbody/scenarios/vv/*.toml`` in the installed package; ``scenarios/`` in a source
checkout is the same directory), so a user with only the wheel can run, list and copy them:
``dynbody examples``, ``dynbody examples copy NAME [DIR]``, ``dynbody run NAME``.

An example's description is the first sentence of its file's leading comment. The documentation pages
(``dynbody/docs/*.md``, the sources of the Sphinx site) are printed by ``dynbody docs PAGE``.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "Example",
    "ExampleError",
    "SCENARIOS_ROOT",
    "examples",
    "example_path",
    "copy_example",
    "verification_scenarios_dir",
    "DOCS_ROOT",
    "doc_pages",
    "doc_page",
]

#: The directory of the shipped scenarios (``examples/`` and ``vv/`` below it).
SCENARIOS_ROOT = Path(__file__).resolve().parent / "scenarios"


class ExampleError(LookupError):
    """An unknown example name, or a copy that would overwrite a file."""


@dataclass(frozen=True)
class Example:
    """A shipped example scenario: its ``name`` (the file stem), ``path`` and one-line
    ``description``."""

    name: str
    path: Path
    description: str


def _description(path: Path) -> str:
    """The first sentence of the file's leading comment block."""
    words: list[str] = []
    with path.open(encoding="utf-8") as handle:
        for line in handle:
            text = line.strip()
            if not text.startswith("#") or not text.lstrip("#").strip():
                break
            words.append(text.lstrip("#").strip())
    block = " ".join(words)
    end = block.find(". ")
    return block if end < 0 else block[: end + 1]


def examples() -> list[Example]:
    """The shipped example scenarios, sorted by name."""
    directory = SCENARIOS_ROOT / "examples"
    return [Example(p.stem, p, _description(p)) for p in sorted(directory.glob("*.toml"))]


def example_path(name: str) -> Path:
    """The file of the example ``name`` (``"docking"`` or ``"docking.toml"``);
    :class:`ExampleError` naming the shipped examples if there is none."""
    stem = name[:-5] if name.endswith(".toml") else name
    for example in examples():
        if example.name == stem:
            return example.path
    names = ", ".join(e.name for e in examples())
    raise ExampleError(f"no example named {name!r}; the shipped examples are: {names}")


def copy_example(name: str, directory: str | Path = ".", *, overwrite: bool = False) -> Path:
    """Copies the example ``name`` into ``directory`` (created if missing) as
    ``<name>.toml``, to edit and run; returns the new file. An existing file is kept
    (:class:`ExampleError`) unless ``overwrite``."""
    source = example_path(name)
    target_dir = Path(directory)
    target = target_dir / source.name
    if target.exists() and not overwrite:
        raise ExampleError(f"{target} exists; remove it or pass --force to overwrite it")
    target_dir.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, target)
    return target


def verification_scenarios_dir() -> Path:
    """The directory of the shipped verification scenarios."""
    return SCENARIOS_ROOT / "vv"


#: The directory of the documentation pages shipped with the package (Markdown).
DOCS_ROOT = Path(__file__).resolve().parent / "docs"


def doc_pages() -> list[tuple[str, str]]:
    """The shipped documentation pages: ``(name, title)`` in the site's order (the index
    first), the title being the page's first heading."""
    pages = []
    for path in sorted(DOCS_ROOT.glob("*.md"), key=lambda p: (p.stem != "index", p.stem)):
        title = next((line.lstrip("#").strip() for line in path.open(encoding="utf-8") if line.startswith("#")), "")
        pages.append((path.stem, title))
    return pages


def doc_page(name: str) -> Path:
    """The file of the documentation page ``name`` (``"scenarios"``);
    :class:`ExampleError` naming the pages if there is none."""
    stem = name[:-3] if name.endswith(".md") else name
    path = DOCS_ROOT / f"{stem}.md"
    if not path.is_file():
        names = ", ".join(n for n, _ in doc_pages())
        raise ExampleError(f"no documentation page named {name!r}; the pages are: {names}")
    return path
