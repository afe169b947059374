"""Independent reader: Foxglove's own stack (@mcap/core + @foxglove/rosmsg2-serialization, Node.js) decodes a
bag of a real run from the schemas stored in it, with the same counts and values as the rig wrote."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import hbm_sim
from hbm_bags import write_run_bag

CHECK = Path(__file__).resolve().parents[2] / "bags" / "foxglove_check"


@pytest.mark.skipif(shutil.which("node") is None, reason="Node.js is not installed (make setup installs the npm "
                    "packages only when npm exists)")
@pytest.mark.parametrize("compression", ["none", "lz4", "zstd"])
def test_foxglove_reader_decodes_every_message_of_a_real_run(tmp_path: Path, compression: str) -> None:
    if not (CHECK / "node_modules" / "@mcap" / "core").is_dir():
        pytest.skip(f"{CHECK}/node_modules missing: run 'make setup' (npm ci)")
    result = hbm_sim.run_test("thorax_frontal_lebarbe2012_4_3", "50M", {"duration_s": 0.03})
    bag = write_run_bag(result, tmp_path / "bag", run_id="foxglove_check", compression=compression)
    out = subprocess.run(["node", str(CHECK / "read_bag.mjs"), str(bag)], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout)
    from rosbags.rosbag2 import Reader

    with Reader(bag) as reader:
        expected = {c.topic: (c.msgtype, c.msgcount) for c in reader.connections}
    assert {t: (v["type"], v["count"]) for t, v in summary["topics"].items()} == expected
    blocks = summary["channel_blocks"]
    assert blocks["layout_ok"]
    assert blocks["sequences"] == list(range(expected["/hbm/channels"][1]))
    assert blocks["samples"] == len(result.time_s)
    assert blocks["codes"] == list(result.channels)
    total = float(sum(np.sum(v) for v in result.channels.values()))
    assert blocks["data_sum"] == pytest.approx(total, rel=1e-12, abs=1e-9)
