"""Digests of the recordings of every shipped scenario, to show a change is behaviour-free.

Runs each example and verification scenario shipped in the package (``dynbody.examples``),
and prints one line per scenario: its name, the number of samples and a SHA-256 of the
recording's times, column names, values (as IEEE-754 bytes, so a one-ulp change shows),
reference frames, and the final time and state of every frame. Save the output before a change and compare after::

    python tools/recording_digests.py > before.txt
    ... change ...
    python tools/recording_digests.py | diff before.txt -

``--check FILE`` compares with a saved file and exits 1 on any difference.
"""

from __future__ import annotations

import argparse
import hashlib
import pathlib
import sys

import dynbody
import numpy as np
from dynbody.examples import examples, verification_scenarios_dir


def scenario_paths() -> list[tuple[str, pathlib.Path]]:
    paths = [(f"examples/{e.name}", pathlib.Path(e.path)) for e in sorted(examples(), key=lambda e: e.name)]
    vv = pathlib.Path(verification_scenarios_dir())
    paths += [(f"vv/{p.stem}", p) for p in sorted(vv.glob("*.toml"))]
    return paths


def digest(path: pathlib.Path) -> tuple[int, str]:
    sim = dynbody.load_scenario(str(path))
    sim.run()
    rec = sim.recording
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(rec.times, dtype="<f8").tobytes())
    h.update("\0".join(rec.columns).encode())
    h.update(np.ascontiguousarray(rec.values, dtype="<f8").tobytes())
    h.update(repr(sorted(rec.reference_frames.items())).encode())
    h.update(repr(sim.world.time).encode())
    # and the final state of every frame (some verification scenarios record nothing)
    world = sim.world
    for frame in world.frame_names():
        state = world.state(frame)
        h.update(frame.encode())
        for part in (state.position, state.velocity, state.quaternion, state.ang_vel):
            h.update(np.ascontiguousarray(part, dtype="<f8").tobytes())
    return len(rec), h.hexdigest()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", type=pathlib.Path, help="a saved output to compare with")
    args = parser.parse_args()
    lines = []
    for name, path in scenario_paths():
        samples, hexdigest = digest(path)
        lines.append(f"{name} {samples} {hexdigest}")
    text = "\n".join(lines) + "\n"
    if args.check is None:
        sys.stdout.write(text)
        return 0
    saved = args.check.read_text()
    if saved == text:
        print(f"all {len(lines)} recordings bit-identical to {args.check}")
        return 0
    sys.stdout.write(text)
    print(f"recordings differ from {args.check}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    raise SystemExit(main())
