"""The README's Python examples run as written (in order, as one session), and say what
they claim."""

import pathlib
import re

import numpy as np

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_python_examples_run(monkeypatch):
    monkeypatch.chdir(README.parent)  # the examples use paths relative to the repository
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    assert len(blocks) >= 4
    namespace: dict = {}
    exec(compile("\n".join(blocks), str(README), "exec"), namespace)
    # Claims made in the comments of the examples:
    c = namespace["c"]
    assert c.mass == 422000.0
    np.testing.assert_allclose(c.center_of_mass, [2000.0 * 11.5 / 422000.0, 0.0, 0.0], atol=1e-12)
    assert namespace["rates"].shape == (61, 3)
    s = namespace["s"]  # the station relative to the rotating Earth: v = 7668.6 − ω r
    np.testing.assert_allclose(s.velocity[1], 7668.6 - 7.2921159e-5 * 6.778e6, rtol=1e-12)
