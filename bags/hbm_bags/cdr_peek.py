"""Read the few leading fields the recorder and replayer need straight from CDR bytes (no decoding).

Every hbm_msgs message starts with ``std_msgs/Header`` (stamp sec int32, nanosec uint32, frame_id
string) and rosgraph_msgs/Clock with ``builtin_interfaces/Time``. Layout: 4-byte encapsulation header
(byte 1: 0x01 little endian, 0x00 big endian), then fields aligned to their size relative to the
payload start (OMG CDR, XCDR1 as used by rmw_fastrtps).
"""

from __future__ import annotations

import struct
from collections.abc import Sequence
from typing import Any, Literal, NamedTuple

import numpy as np

from .errors import BagReadError

Endian = Literal["<", ">"]  # struct / numpy byte-order character of a CDR payload
_U32 = {e: struct.Struct(e + "I") for e in "<>"}
_BLOCK_FIXED = {e: struct.Struct(e + "QQdiII") for e in "<>"}  # sequence .. samples_per_channel of a ChannelBlock
_F64 = {e: np.dtype(e + "f8") for e in "<>"}


def _endian(raw: bytes | memoryview) -> Endian:
    if len(raw) < 12:
        raise BagReadError(f"CDR message of {len(raw)} bytes is too short for a header")
    return "<" if raw[1] & 1 else ">"


def stamp_ns(raw: bytes | memoryview) -> int:
    """Header stamp (or Clock time) of a CDR message in ns: sec * 1e9 + nanosec."""
    e = _endian(raw)
    sec, nsec = struct.unpack_from(e + "iI", raw, 4)
    return sec * 1_000_000_000 + nsec


def _string_end(raw: bytes | memoryview, e: str, off: int) -> tuple[str, int]:
    off = (off + 3) & ~3
    if 4 + off + 4 > len(raw):
        raise BagReadError("CDR string runs past the end of the message")
    (n,) = _U32[e].unpack_from(raw, 4 + off)
    start = 4 + off + 4
    if start + n > len(raw):
        raise BagReadError("CDR string runs past the end of the message")
    text = bytes(raw[start : start + max(n - 1, 0)]).decode("utf-8", errors="replace")
    return text, off + 4 + n


def _after_run_id(raw: bytes | memoryview) -> tuple[Endian, str, int]:
    """Endianness, run_id and the 8-aligned payload offset after it, of a message laid out as header, run_id,
    then a uint64 (ChannelBlock, SegmentStateBlock, ContactBlock, SegmentStates, ContactForces)."""
    e = _endian(raw)
    _frame, off = _string_end(raw, e, 8)  # after the stamp
    run_id, off = _string_end(raw, e, off)
    return e, run_id, (off + 7) & ~7


def _channel_block_fixed(raw: bytes | memoryview) -> tuple[Endian, str, tuple[int, int, float, int, int, int], int]:
    """Endianness, run_id, (sequence, first_sample_index, sample_period, time sec, time nanosec,
    samples_per_channel) of a CDR ChannelBlock, and the payload offset after them."""
    e, run_id, off = _after_run_id(raw)
    if 4 + off + 36 > len(raw):
        raise BagReadError("ChannelBlock CDR too short for its fixed-size fields")
    return e, run_id, _BLOCK_FIXED[e].unpack_from(raw, 4 + off), off + 36


def channel_block_ids(raw: bytes | memoryview) -> tuple[str, int, int]:
    """``(run_id, sequence, samples_per_channel)`` of a CDR-encoded hbm_msgs/ChannelBlock."""
    _e, run_id, fixed, _off = _channel_block_fixed(raw)
    return run_id, fixed[0], fixed[5]


def run_id_and_index(raw: bytes | memoryview) -> tuple[str, int]:
    """``(run_id, first uint64 field)`` of an hbm_msgs message laid out as header, run_id, uint64: the block
    ``sequence`` of ChannelBlock / SegmentStateBlock / ContactBlock, the ``sample_index`` of SegmentStates /
    ContactForces."""
    e, run_id, off = _after_run_id(raw)
    if 4 + off + 8 > len(raw):
        raise BagReadError("CDR message too short for the uint64 after its run_id")
    (index,) = struct.unpack_from(e + "Q", raw, 4 + off)
    return run_id, int(index)


def string_after_header(raw: bytes | memoryview, index: int) -> str:
    """The ``index``-th string field after the std_msgs/Header of a CDR message whose first fields
    after the header are strings (RunStatus: 0 source_node, 1 run_id; ChannelBlock: 0 run_id)."""
    e = _endian(raw)
    _frame, off = _string_end(raw, e, 8)
    for _ in range(index):
        _skip, off = _string_end(raw, e, off)
    value, _off = _string_end(raw, e, off)
    return value


def run_id_of(raw: bytes | memoryview, strings_before: int) -> str:
    """``run_id`` of an hbm_msgs message: the string after the header and ``strings_before`` other strings
    (0 for ChannelBlock, SegmentStates, ContactForces; 1 - source_node - for RunStatus and the reports)."""
    return string_after_header(raw, strings_before)


class ChannelBlockCDR(NamedTuple):
    """The fields of one CDR-encoded hbm_msgs/ChannelBlock, ``data`` as a read-only float64 view (an immutable
    record; a named tuple because a run has one per block: 0.30 us to make against a frozen dataclass's 1.1 us, hot)."""

    run_id: str
    sequence: int
    first_sample_index: int
    sample_period: float
    first_sample_time_ns: int
    samples_per_channel: int
    codes: tuple[str, ...]
    units: tuple[str, ...]
    data: np.ndarray  # (len(codes) * samples_per_channel,) channel-major, as in the message


def _string_seq(payload: bytes, e: str, off: int, gaps: list[int]) -> tuple[tuple[str, ...], int]:
    """A CDR string[] at offset ``off`` of ``payload`` (the message after its 4-byte encapsulation header);
    the end of each element goes to ``gaps`` (alignment padding may follow it).

    Each element is a uint32 length (with the terminating NUL), the bytes, then padding to the next 4-byte
    boundary. The loop is kept to a few operations per element: a run's first ChannelBlock holds some 150-180.
    """
    off = (off + 3) & ~3
    end = len(payload)
    if off + 4 > end:
        raise BagReadError("CDR string sequence runs past the end of the message")
    unpack = _U32[e].unpack_from
    (count,) = unpack(payload, off)
    off += 4
    out = []
    for _ in range(count):
        off = (off + 3) & ~3
        if off + 4 > end:
            raise BagReadError("CDR string runs past the end of the message")
        (n,) = unpack(payload, off)
        start = off + 4
        off = start + n
        if off > end:
            raise BagReadError("CDR string runs past the end of the message")
        out.append(payload[start : off - 1 if n else off].decode("utf-8", "replace"))
        gaps.append(off)
    return tuple(out), off


def _padding(gaps: Sequence[int]) -> np.ndarray:
    """Offsets of the padding bytes after each offset in ``gaps`` up to its next multiple of 4."""
    at = np.asarray(gaps, dtype=np.intp)
    width = -at & 3
    if not width.any():
        return np.zeros(0, dtype=np.intp)
    first = np.repeat(at, width)
    return first + np.arange(first.size) - np.repeat(np.cumsum(width) - width, width)


class NamesKey:
    """The codes and units of a decoded ChannelBlock as the message holds them, for recognising them in the next
    block without decoding them again.

    ``raw``: the names' bytes as found (serializers leave the alignment padding between strings undefined);
    ``gaps``: the offsets, relative to the start of the codes, after which padding may follow (the codes start at
    a multiple of 4, 36 bytes after the 8-aligned fixed fields, so these offsets align as the payload's do).
    ``content`` (the bytes with their padding zeroed) and ``pads`` (where that padding is) are worked out on first
    use: a block whose names are byte for byte the previous block's needs neither. ``head``: the block's
    encapsulation header and its frame_id and run_id as bytes (from byte 12, after the stamp, to the fixed-size
    fields at payload offset ``fixed_at``): a block with the same bytes there has its fields there too.
    """

    __slots__ = ("raw", "gaps", "head", "fixed_at", "_pads", "_content")

    def __init__(self, raw: bytes = b"", gaps: tuple[int, ...] = (), head: bytes = b"", fixed_at: int = 0) -> None:
        self.raw, self.gaps, self.head, self.fixed_at = raw, gaps, head, fixed_at
        self._pads: np.ndarray | None = None
        self._content: bytes | None = None

    @property
    def pads(self) -> np.ndarray:
        """Offsets of the padding bytes in the names, relative to the start of the codes."""
        if self._pads is None:
            self._pads = _padding(self.gaps)
        return self._pads

    @property
    def content(self) -> bytes:
        """The names' bytes with their padding zeroed."""
        if self._content is None:
            self._content = _zero_pads(self.raw, self.pads)
        return self._content

    def with_head(self, head: bytes, fixed_at: int) -> NamesKey:
        """The same names behind another head (frame_id / run_id bytes)."""
        key = NamesKey(self.raw, self.gaps, head, fixed_at)
        key._pads, key._content = self._pads, self._content
        return key


def _zero_pads(raw: bytes | memoryview, pads: np.ndarray) -> bytes:
    seg = np.frombuffer(raw, dtype=np.uint8).copy()
    seg[pads] = 0
    return seg.tobytes()


def _same_names(raw: bytes | memoryview, start: int, key: NamesKey) -> bool:
    n = len(key.raw)
    if n == 0 or start + n > len(raw):
        return False
    here = bytes(raw[start : start + n])
    if here == key.raw:  # the same bytes, padding included (this package's writer zeroes it; rclpy repeats it)
        return True
    return _zero_pads(here, key.pads) == key.content


def _head(raw: bytes | memoryview, fixed_at: int) -> bytes:
    """A ChannelBlock's encapsulation header and the bytes from its frame_id to its fixed-size fields (payload
    offset `fixed_at`): everything before those fields but the stamp."""
    return bytes(raw[:4]) + bytes(raw[12 : 4 + fixed_at])


def channel_block_cdr(raw: bytes | memoryview, previous: ChannelBlockCDR | None = None,
                      previous_names: NamesKey | None = None) -> tuple[ChannelBlockCDR, NamesKey]:
    """Decode a CDR-encoded hbm_msgs/ChannelBlock (the layout of its .msg file, XCDR1) without rosbags.

    ``previous``/``previous_names``: the last block and its :class:`NamesKey`; when this block names the
    same channels (every block of a run does), its tuples are reused instead of decoded again.
    Returns the block and its NamesKey. Raises BagReadError for a message that is too short or whose
    data length is not channels x samples.
    """
    last = previous_names if previous is not None else None  # the previous block's key, when there is one
    if previous is not None and last is not None and last.head and _head(raw, last.fixed_at) == last.head:
        # the same byte order, frame_id and run_id as the previous block: its fixed fields lie where they did
        e: Endian = "<" if raw[1] & 1 else ">"
        run_id, fixed_at = previous.run_id, last.fixed_at
        if 4 + fixed_at + 36 > len(raw):
            raise BagReadError("ChannelBlock CDR too short for its fixed-size fields")
        seq, first, period, t_sec, t_nsec, samples = _BLOCK_FIXED[e].unpack_from(raw, 4 + fixed_at)
        off = fixed_at + 36
    else:
        e, run_id, (seq, first, period, t_sec, t_nsec, samples), off = _channel_block_fixed(raw)
        fixed_at = off - 36
    names_start = off
    if previous is not None and last is not None and _same_names(raw, 4 + off, last):
        codes, units, off = previous.codes, previous.units, off + len(last.raw)
        key = last
        if key.fixed_at != fixed_at or key.head != _head(raw, fixed_at):
            key = key.with_head(_head(raw, fixed_at), fixed_at)
    else:
        payload = bytes(raw[4:])  # one copy of the message: bytes slices decode faster than memoryview slices
        gaps = [off]  # where padding may follow: before the codes' count, after every code and unit
        codes, off = _string_seq(payload, e, off, gaps)
        units, off = _string_seq(payload, e, off, gaps)
        if len(units) != len(codes):
            raise BagReadError(f"ChannelBlock sequence {seq}: {len(codes)} codes but {len(units)} units")
        gaps.pop()  # the padding after the last unit belongs to the data length's alignment, not to the names
        key = NamesKey(payload[names_start:off], tuple(g - names_start for g in gaps), _head(raw, fixed_at), fixed_at)
    off = (off + 3) & ~3
    if 4 + off + 4 > len(raw):
        raise BagReadError("ChannelBlock CDR too short for its data length")
    (count,) = _U32[e].unpack_from(raw, 4 + off)
    off = (off + 4 + 7) & ~7
    if 4 + off + 8 * count > len(raw):
        raise BagReadError(f"ChannelBlock CDR holds fewer than the {count} data values it declares")
    data = np.frombuffer(raw, dtype=_F64[e], count=count, offset=4 + off)
    if count != samples * len(codes):
        raise BagReadError(f"ChannelBlock sequence {seq}: {count} values for {len(codes)} channels x "
                           f"{samples} samples")
    return ChannelBlockCDR(run_id, seq, first, period, t_sec * 1_000_000_000 + t_nsec, samples, codes, units,
                           data), key


_STATUS_STRINGS = ("source_node", "run_id", "load_case", "subject", "overrides_yaml", "model_hash")
_STATUS_NUMBERS = {e: struct.Struct(e + "dQQQQB") for e in "<>"}  # sample_rate_hz .. state


def run_status_cdr(raw: bytes | memoryview) -> dict[str, Any]:
    """A CDR-encoded hbm_msgs/RunStatus (the layout of its .msg file, XCDR1) as the dict of its fields that
    ``to_plain`` makes of the rosbags-decoded message (header, six strings, sample_rate_hz, four counts, state,
    reason; no constants). Raises BagReadError for a message that is too short."""
    e = _endian(raw)
    sec, nanosec = struct.unpack_from(e + "iI", raw, 4)
    frame_id, off = _string_end(raw, e, 8)
    out: dict[str, Any] = {"header": {"stamp": {"sec": sec, "nanosec": nanosec}, "frame_id": frame_id}}
    for name in _STATUS_STRINGS:
        out[name], off = _string_end(raw, e, off)
    off = (off + 7) & ~7
    layout = _STATUS_NUMBERS[e]
    if 4 + off + layout.size > len(raw):
        raise BagReadError("RunStatus CDR too short for its numeric fields")
    (out["sample_rate_hz"], out["expected_samples"], out["samples_done"], out["blocks_done"], out["blocks_missing"],
     out["state"]) = layout.unpack_from(raw, 4 + off)
    out["reason"], _off = _string_end(raw, e, off + layout.size)
    return out
