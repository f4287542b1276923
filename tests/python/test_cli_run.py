"""The command line ``dynbody run SCENARIO.toml``: the Parquet or CSV it writes, its summary,
its errors."""

import csv
import pathlib
import shutil
import subprocess
import sys

import dynbody
import numpy as np
import pytest
from dynbody import cli

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "scenarios" / "examples" / "tumbling_tug.toml"


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "dynbody", *args], capture_output=True, text=True, timeout=120, cwd=cwd
    )


@pytest.fixture
def example(tmp_path):
    """The example copied into a temporary directory (its CSV goes next to it)."""
    path = tmp_path / "tumbling_tug.toml"
    shutil.copy(EXAMPLE, path)
    return path


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def test_run_writes_the_scenarios_csv_next_to_it(example, tmp_path):
    # The file is relative to the scenario, not the cwd.
    result = run("run", str(example), "--format", "csv", cwd=REPO)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    out = tmp_path / "tumbling_tug.csv"
    header, data = read_csv(out)
    reference = dynbody.load_scenario(EXAMPLE)
    reference.run()
    rec = reference.recording
    assert header == ["time", *rec.columns]
    np.testing.assert_array_equal(data[:, 0], rec.times)
    np.testing.assert_array_equal(data[:, 1:], rec.values)
    lines = result.stdout.splitlines()
    assert "6000 steps of 0.01 s (rk4)" in lines[0] and "60 s simulated" in lines[0] and "wall time" in lines[0]
    assert f"61 samples of 5 variables -> {out}" in lines[1]
    assert "final recorded states (t = 60 s):" in lines[2]
    rate = next(line for line in lines if "tug.composite_body.ang_vel" in line)
    values = [float(x) for x in rate.split("[")[1].rstrip("]").split(",")]
    assert max(abs(v) for v in values) < 1e-9
    assert len(lines) == 3 + 5


def test_default_is_parquet_in_the_out_directory(example, tmp_path):
    import pyarrow.parquet as pq

    # Without a `[recording] file` the recording is named after the scenario, in Parquet.
    example.write_text(example.read_text().replace('file = "tumbling_tug.csv"\n', ""))
    out_dir = tmp_path / "results"
    assert cli.main(["run", str(example), "--out", str(out_dir), "-q"]) == 0
    table = pq.read_table(out_dir / "tumbling_tug.parquet")
    reference = dynbody.load_scenario(EXAMPLE)
    reference.run()
    rec = reference.recording
    assert table.column_names == ["time", *rec.columns]
    np.testing.assert_array_equal(table.column("time").to_numpy(), rec.times)
    for k, name in enumerate(rec.columns):
        np.testing.assert_array_equal(table.column(name).to_numpy(), rec.values[:, k])


def test_output_option_and_quiet(example, tmp_path):
    out = tmp_path / "elsewhere.csv"
    assert cli.main(["run", str(example), "--output", str(out), "--quiet"]) == 0
    assert out.is_file() and not (tmp_path / "tumbling_tug.csv").exists()
    header, data = read_csv(out)
    assert header[0] == "time" and data.shape == (61, 17)


def test_quiet_prints_nothing(example, capsys):
    assert cli.main(["run", str(example), "-q"]) == 0
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err == ""


def test_scenario_without_a_recording_file(tmp_path, capsys):
    text = EXAMPLE.read_text(encoding="utf-8").replace('file = "tumbling_tug.csv"\n', "")
    path = tmp_path / "nofile.toml"
    path.write_text(text, encoding="utf-8")
    assert cli.main(["run", str(path), "--no-progress"]) == 0
    out = capsys.readouterr().out
    # Named after the scenario when it names no file.
    assert f"-> {tmp_path / 'nofile.parquet'}" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["nofile.parquet", "nofile.toml"]


def test_errors_are_one_line_with_exit_code_2(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[simulation]\nduration = 1.0\nstep = 0.1\nsteps = 3\n", encoding="utf-8")
    for args, start in [
        (["run", str(bad)], f"dynbody: error: {bad}:4:1: unknown field `steps`"),
        (["run", str(tmp_path / "missing.toml")], "dynbody: error: "),
        (["run", str(EXAMPLE), "--output", str(bad / "dir.csv")], "dynbody: error: "),
    ]:
        result = run(*args)
        assert result.returncode == 2, (args, result.stdout)
        assert result.stderr.startswith(start), result.stderr
        assert len(result.stderr.splitlines()) == 1 and "Traceback" not in result.stderr
    assert bad.is_file()


def test_usage_errors():
    assert cli.main(["run"]) == 2  # the scenario is required
    assert cli.main(["run", "--help"]) == 0
