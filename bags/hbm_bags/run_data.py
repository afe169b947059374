"""A recorded run as plain numpy: channels (code -> samples, SI), time, run statuses and reports."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .cdr_peek import ChannelBlockCDR, NamesKey, channel_block_cdr, run_status_cdr
from .errors import BagError, BagReadError
from .msgdefs import message_definition, type_hash
from .reader import BagReader
from .topics import (
    RIG_TOPIC_TYPES,
    STATE_NAMES,
    TOPIC_CHANNELS,
    TOPIC_INJURY_REPORT,
    TOPIC_RATING_REPORT,
    TOPIC_RUN_STATUS,
)

CHANNEL_BLOCK_TYPE = RIG_TOPIC_TYPES[TOPIC_CHANNELS]


@dataclass
class RunRecord:
    """Everything :func:`load_run` takes out of a bag.

    ``channels``: code -> (n,) float64 samples in SI units (NaN where a block is missing), the rows of one
    table (an ``hbm_injury.ChannelRows`` when hbm_injury is installed, else a dict);
    ``time_s``: (n,) sim time of each sample (s); ``statuses``: the last RunStatus of each source
    node as a dict; ``injury_reports`` / ``rating_reports``: the decoded report messages as dicts
    (the last one per source node); ``reproduction``: the ``hbm_run`` metadata record.
    """

    path: Path
    run_id: str
    time_s: np.ndarray
    channels: Mapping[str, np.ndarray]
    units: dict[str, str]
    sample_rate_hz: float
    blocks: int
    missing_sequences: list[int]
    statuses: dict[str, dict[str, Any]] = field(default_factory=dict)
    injury_reports: dict[str, dict[str, Any]] = field(default_factory=dict)
    rating_reports: dict[str, dict[str, Any]] = field(default_factory=dict)
    reproduction: dict[str, str] = field(default_factory=dict)
    versions: dict[str, str] = field(default_factory=dict)
    attachments: dict[str, bytes] = field(default_factory=dict)

    @property
    def case_id(self) -> str:
        return self.reproduction.get("load_case") or self._status_field("load_case")

    @property
    def subject_id(self) -> str:
        return self.reproduction.get("subject") or self._status_field("subject")

    @property
    def state(self) -> str:
        """State of the run as the simulator (or else any node) reported it last."""
        for node, st in self.statuses.items():
            if "sim" in node:
                return STATE_NAMES.get(int(st["state"]), str(st["state"]))
        for st in self.statuses.values():
            return STATE_NAMES.get(int(st["state"]), str(st["state"]))
        return "unknown"

    def _status_field(self, key: str) -> str:
        for st in self.statuses.values():
            if st.get(key):
                return str(st[key])
        return ""


_MESSAGE_FIELDS: dict[type, tuple[str, ...]] = {}  # rosbags message class -> its data fields (no constants)


def to_plain(obj: Any) -> Any:
    """A rosbags message object -> nested dicts/lists/floats (JSON-ready); numpy arrays -> lists."""
    kind = type(obj)
    if kind is str or kind is int or kind is float or kind is bool:
        return obj
    names = _MESSAGE_FIELDS.get(kind)
    if names is None and hasattr(obj, "__dataclass_fields__"):
        names = _MESSAGE_FIELDS[kind] = tuple(
            k for k in obj.__dataclass_fields__ if not k.startswith("__") and not k.isupper())
    if names is not None:
        out = {}
        for k in names:  # the scalar fields (most of a message) without a call each
            value = getattr(obj, k)
            vkind = type(value)
            out[k] = value if vkind is str or vkind is int or vkind is float or vkind is bool else to_plain(value)
        return out
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, list | tuple):
        return [to_plain(x) for x in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def _layout_is_ours(bag: BagReader, topic: str) -> bool:
    """True when the bag's type of `topic` is the one this package decodes straight from CDR (same RIHS01 type
    hash, or the same schema text); otherwise rosbags decodes it from the bag's schema."""
    info = bag.topics.get(topic)
    if info is None:
        return False
    msgtype = RIG_TOPIC_TYPES[topic]
    ours = type_hash(msgtype)
    if ours and info.type_description_hash:
        return info.type_description_hash == ours
    try:
        return bag.schema_text(msgtype) == message_definition(msgtype)
    except BagError:
        return False


def _channel_block_layout_is_ours(bag: BagReader) -> bool:
    """_layout_is_ours for /hbm/channels (ChannelBlock)."""
    return _layout_is_ours(bag, TOPIC_CHANNELS)


def _from_decoded(msg: Any, where: Path) -> ChannelBlockCDR:
    data = np.asarray(msg.data, dtype=np.float64)
    n, codes, units = int(msg.samples_per_channel), tuple(msg.codes), tuple(msg.units)
    if len(units) != len(codes):
        raise BagReadError(f"ChannelBlock sequence {msg.sequence}: {len(codes)} codes but {len(units)} units", where)
    if data.size != n * len(codes):
        raise BagReadError(f"ChannelBlock sequence {msg.sequence}: {data.size} values for {len(codes)} "
                           f"channels x {n} samples", where)
    t = msg.first_sample_time
    return ChannelBlockCDR(msg.run_id, int(msg.sequence), int(msg.first_sample_index), float(msg.sample_period),
                           int(t.sec) * 1_000_000_000 + int(t.nanosec), n, codes, units, data)


def _channels(table: np.ndarray, codes: list[str]) -> Mapping[str, np.ndarray]:
    """code -> row of `table`: as an hbm_injury.ChannelRows when hbm_injury is installed (its evaluate then
    reads the rows without checking and stacking them again), else a dict of the same views."""
    try:
        from hbm_injury import ChannelRows
    except ImportError:
        return {code: table[k] for k, code in enumerate(codes)}
    return ChannelRows(table, codes)


def _codes_and_units(blocks: list[ChannelBlockCDR]) -> tuple[list[str], dict[str, str]]:
    """Every channel code of the blocks once, in order of first appearance, and code -> unit (the first unit
    given; the decoders refuse a block whose units do not pair with its codes). Blocks that share the first
    block's codes tuple (the decoder hands on the same tuple for the same names) add nothing after it."""
    first = blocks[0]
    if all(b.codes is first.codes and b.units is first.units for b in blocks):
        units = dict(zip(first.codes, first.units, strict=False))
        if len(units) == len(first.codes):  # no code twice: the dict holds them in order
            return list(units), units
    codes: list[str] = []
    units = {}
    for b in blocks:
        for code, unit in zip(b.codes, b.units, strict=False):
            if code not in units:
                codes.append(code)
                units[code] = unit
    return codes, units


def _cover_every_sample(ordered: list[ChannelBlockCDR], codes: tuple[str, ...]) -> bool:
    """Whether the blocks, in sequence order, all name `codes` and follow each other from sample 0 without a gap
    (then they fill the whole (channels, samples) table)."""
    at = 0
    for b in ordered:
        if b.first_sample_index != at or b.codes != codes:
            return False
        at += b.samples_per_channel
    return True


def load_run(path: str | Path, run_id: str | None = None) -> RunRecord:
    """Read the channel blocks, statuses and reports of one run from a bag.

    ``run_id``: which run when a bag holds several (default: the only one; more than one raises).
    """
    bag = BagReader(path)
    blocks: dict[int, ChannelBlockCDR] = {}
    runs: list[str] = []
    statuses: dict[str, dict[str, Any]] = {}
    injury: dict[str, dict[str, Any]] = {}
    rating: dict[str, dict[str, Any]] = {}
    fast = _channel_block_layout_is_ours(bag)
    fast_status = _layout_is_ours(bag, TOPIC_RUN_STATUS)
    prev: ChannelBlockCDR | None = None
    names: NamesKey | None = None
    for raw in bag.messages([TOPIC_CHANNELS, TOPIC_RUN_STATUS, TOPIC_INJURY_REPORT, TOPIC_RATING_REPORT], copy=False):
        if raw.topic == TOPIC_CHANNELS:
            if fast:
                try:
                    block, names = channel_block_cdr(raw.data, prev, names)
                except BagReadError as exc:
                    raise BagReadError(f"message on {raw.topic} at log time {raw.log_time_ns} ns: {exc}",
                                       bag.mcap_path) from None
                prev = block
            else:
                block = _from_decoded(bag.decode(raw), bag.mcap_path)
            rid = block.run_id
            if rid not in runs:
                runs.append(rid)
            if run_id is not None and rid != run_id:
                continue
            if run_id is None and rid != runs[0]:
                continue
            blocks[block.sequence] = block
            continue
        if raw.topic == TOPIC_RUN_STATUS and fast_status:
            try:
                plain = run_status_cdr(raw.data)
            except BagReadError as exc:
                raise BagReadError(f"message on {raw.topic} at log time {raw.log_time_ns} ns: {exc}",
                                   bag.mcap_path) from None
        else:
            plain = to_plain(bag.decode(raw))
        if run_id is None or plain["run_id"] == run_id:
            target = {TOPIC_RUN_STATUS: statuses, TOPIC_INJURY_REPORT: injury, TOPIC_RATING_REPORT: rating}
            target[raw.topic][plain["source_node"] or "?"] = plain
    if run_id is None and len(runs) > 1:
        raise BagReadError(f"bag holds {len(runs)} runs ({', '.join(runs)}); pass run_id", bag.mcap_path)
    if run_id is not None and run_id not in runs:
        raise BagReadError(f"no channel blocks of run {run_id!r} (runs: {', '.join(runs) or 'none'})",
                           bag.mcap_path)
    if not blocks:
        raise BagReadError(f"bag has no {TOPIC_CHANNELS} messages", bag.mcap_path)
    seqs = sorted(blocks)
    expected = max([seqs[-1] + 1] + [int(st.get("blocks_done", 0)) for st in statuses.values()])
    missing = sorted(set(range(expected)) - set(seqs))
    first = blocks[seqs[0]]
    period = float(first.sample_period)
    if not period > 0:
        raise BagReadError(f"ChannelBlock sequence {seqs[0]} has sample_period={period}", bag.mcap_path)
    n_total = max(b.first_sample_index + b.samples_per_channel for b in blocks.values())
    codes, units = _codes_and_units(list(blocks.values()))
    same_codes = tuple(codes)
    # one row per channel (the channels are its rows); NaN where no block gave a sample
    if not missing and _cover_every_sample([blocks[s] for s in seqs], same_codes):
        table = np.empty((len(codes), n_total))
    else:
        table = np.full((len(codes), n_total), np.nan)
    row: dict[str, int] | None = None
    for seq in seqs:
        b = blocks[seq]
        n, i0 = b.samples_per_channel, b.first_sample_index
        data = b.data.reshape(len(b.codes), n)
        if b.codes == same_codes:
            table[:, i0 : i0 + n] = data
        else:
            if row is None:
                row = {c: k for k, c in enumerate(codes)}
            for c, code in enumerate(b.codes):
                table[row[code], i0 : i0 + n] = data[c]
    out = _channels(table, codes)
    t_first = first.first_sample_time_ns * 1e-9
    t0 = t_first - int(first.first_sample_index) * period
    time_s = t0 + np.arange(n_total) * period
    meta = bag.metadata_records()
    attachments = bag.attachments()
    bag.close()
    return RunRecord(
        path=bag.path,
        run_id=runs[0] if run_id is None else run_id,
        time_s=time_s,
        channels=out,
        units=units,
        sample_rate_hz=1.0 / period,
        blocks=len(seqs),
        missing_sequences=missing,
        statuses=statuses,
        injury_reports=injury,
        rating_reports=rating,
        reproduction=meta.get("hbm_run", {}),
        versions=meta.get("hbm_versions", {}),
        attachments=attachments,
    )
