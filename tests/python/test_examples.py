"""The shipped scenarios (package data), `dynbody examples`, `dynbody run NAME`, the writer
check before a run, and the lock files in step with pyproject.toml."""

import pathlib
import re
import sys
import tomllib

import dynbody
import pytest
from dynbody import cli, examples, verify

REPO = pathlib.Path(__file__).resolve().parents[2]


def test_the_scenarios_are_package_data():
    root = pathlib.Path(dynbody.__file__).resolve().parent / "scenarios"
    assert examples.SCENARIOS_ROOT == root
    names = [e.name for e in examples.examples()]
    assert names == ["docking", "tumbling_tug"]
    for e in examples.examples():
        assert e.path.parent == root / "examples"
        assert len(e.description) > 20, e
    # The verification scenarios are found without any search of the working directory.
    assert verify.verification_scenarios_dir() == root / "vv"
    assert {p.stem for p in (root / "vv").glob("*.toml")} >= {"force_torque", "state_init", "frame_switch"}
    # The repository's scenarios/ is the same directory (a link), so nothing is kept twice.
    assert (REPO / "scenarios").resolve() == root


def test_verify_uses_the_shipped_scenarios_from_anywhere(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv(verify.SCENARIOS_ENV, raising=False)
    verify.set_scenarios_dir(None)
    assert verify.scenarios_dir() == examples.verification_scenarios_dir()


def test_example_lookup_and_unknown_names():
    assert examples.example_path("docking") == examples.example_path("docking.toml")
    with pytest.raises(examples.ExampleError, match="the shipped examples are: docking, tumbling_tug"):
        examples.example_path("dockin")


def test_examples_list_and_copy(tmp_path, capsys):
    assert cli.main(["examples"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"^docking\s+A visiting vehicle docks", out, re.M), out
    assert cli.main(["examples", "copy", "docking", str(tmp_path / "mine")]) == 0
    copied = tmp_path / "mine" / "docking.toml"
    assert copied.read_bytes() == examples.example_path("docking").read_bytes()
    # A second copy does not overwrite the user's edits unless asked to.
    copied.write_text("# edited\n")
    assert cli.main(["examples", "copy", "docking", str(tmp_path / "mine")]) == 2
    assert "exists" in capsys.readouterr().err
    assert copied.read_text() == "# edited\n"
    assert cli.main(["examples", "copy", "docking", str(tmp_path / "mine"), "--force"]) == 0
    assert copied.read_bytes() == examples.example_path("docking").read_bytes()
    assert cli.main(["examples", "copy", "nope", str(tmp_path)]) == 2
    assert "the shipped examples are" in capsys.readouterr().err


def test_run_a_shipped_example_by_name_writes_here(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert cli.main(["run", "tumbling_tug", "--no-progress", "--format", "csv"]) == 0
    assert (tmp_path / "tumbling_tug.csv").is_file()
    # Nothing is written into the installed package.
    assert not (examples.SCENARIOS_ROOT / "examples" / "tumbling_tug.csv").exists()


def test_a_missing_parquet_writer_fails_before_the_run(tmp_path, monkeypatch, capsys):
    """With pyarrow unavailable, `dynbody run` stops at once (exit 2) instead of running the
    whole simulation and then losing its results."""
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # makes `import pyarrow` raise
    monkeypatch.setitem(sys.modules, "pyarrow.parquet", None)
    calls = []
    monkeypatch.setattr(cli, "_run_with_progress", lambda sim, show: calls.append(sim))
    out = tmp_path / "x.parquet"
    assert cli.main(["run", str(examples.example_path("tumbling_tug")), "--output", str(out)]) == 2
    assert "needs pyarrow" in capsys.readouterr().err
    assert calls == [] and not out.exists()


def test_the_format_follows_the_recording_file_suffix(tmp_path, capsys):
    text = examples.example_path("tumbling_tug").read_text()
    text = text.replace('file = "tumbling_tug.csv"', 'file = "spin.csv"', 1)
    scenario = tmp_path / "s.toml"
    scenario.write_text(text)
    assert cli.main(["run", str(scenario), "--no-progress", "--quiet"]) == 0
    assert (tmp_path / "spin.csv").is_file() and not (tmp_path / "spin.parquet").exists()
    # --format wins over the suffix.
    assert cli.main(["run", str(scenario), "--no-progress", "--quiet", "--format", "parquet"]) == 0
    assert (tmp_path / "spin.parquet").is_file()


def _requirement_names(lines):
    names = set()
    for line in lines:
        line = line.split("#")[0].strip()
        if line and not line.startswith("-"):
            names.add(re.split(r"[<>=!~ ;\[]", line)[0].lower().replace("_", "-"))
    return names


def test_requirements_in_matches_the_package_requirements():
    """requirements.in (locked for the wheel smoke test) lists exactly the package's
    dependencies and the packages of its `all` extra."""
    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    wanted = _requirement_names(project["dependencies"] + project["optional-dependencies"]["all"])
    listed = _requirement_names((REPO / "requirements.in").read_text().splitlines())
    assert listed == wanted


def test_every_locked_requirement_is_pinned_with_hashes():
    for lock in ["requirements.lock", "requirements-dev.lock"]:
        text = (REPO / lock).read_text()
        entries = re.findall(r"^([A-Za-z0-9_.\-]+)==(\S+)((?:\s*\\\n\s+--hash=sha256:[0-9a-f]{64})+)", text, re.M)
        heads = re.findall(r"^[A-Za-z0-9_.\-]+[=<>]", text, re.M)
        assert entries and len(entries) == len(heads), lock
    dev = dict(re.findall(r"^([A-Za-z0-9_.\-]+)==(\S+)", (REPO / "requirements-dev.lock").read_text(), re.M))
    runtime = dict(re.findall(r"^([A-Za-z0-9_.\-]+)==(\S+)", (REPO / "requirements.lock").read_text(), re.M))
    for name, version in runtime.items():
        assert dev.get(name) == version, (name, version, dev.get(name))


def test_docs_pages_ship_and_print(capsys):
    pages = dict(examples.doc_pages())
    assert next(iter(pages)) == "index"
    assert {"installation", "tutorial", "scenarios", "conventions", "api", "verification"} <= set(pages)
    assert pages["scenarios"].startswith("Scenario files")
    assert (REPO / "docs").resolve() == examples.DOCS_ROOT
    assert cli.main(["docs"]) == 0
    assert "conventions" in capsys.readouterr().out
    assert cli.main(["docs", "scenarios"]) == 0
    assert capsys.readouterr().out == examples.doc_page("scenarios").read_text(encoding="utf-8")
    assert cli.main(["docs", "nope"]) == 2
    assert "the pages are: index" in capsys.readouterr().err
