"""The header, footer and summary section of an MCAP file, and its indexed metadata and attachment records.

Record layouts follow the MCAP specification (mcap.dev/spec): a record is opcode (uint8), length (uint64),
body; little endian; strings and byte arrays are prefixed with their uint32 length (an attachment's data
with a uint64 length), maps with their uint32 length in bytes. The Footer (op 0x02) is the last record
before the closing magic: summary_start, summary_offset_start (uint64), summary_crc (uint32: CRC32 of the
file from summary_start up to and including summary_offset_start, 0 = not computed). The summary section
holds Schema (0x03), Channel (0x04), Statistics (0x0B), Chunk Index (0x08), Attachment Index (0x0A) and
Metadata Index (0x0D) records, then the Summary Offset records (0x0E), which are not needed here.

The names of the record fields are the specification's, so that these records can stand in for the mcap
library's in what hbm_bags reads. Errors are :class:`BagReadError` without a path (the caller adds it).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field
from typing import Any

from .errors import BagReadError
from .mcap_chunks import RECORD_HEAD, crc32

MAGIC = b"\x89MCAP0\r\n"
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL = 0x01, 0x02, 0x03, 0x04
OP_CHUNK_INDEX, OP_ATTACHMENT, OP_ATTACHMENT_INDEX = 0x08, 0x09, 0x0A
OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX, OP_SUMMARY_OFFSET = 0x0B, 0x0C, 0x0D, 0x0E
FOOTER_SIZE = 1 + 8 + 20  # opcode, length, body

_U16, _U32, _U64 = struct.Struct("<H"), struct.Struct("<I"), struct.Struct("<Q")
_STATISTICS_FIXED = struct.Struct("<QHIIIIQQ")
_CHUNK_INDEX_HEAD = struct.Struct("<QQQQ")  # start and end time, chunk offset and length
_CHUNK_INDEX_SIZES = struct.Struct("<QQ")  # compressed and uncompressed size
_ATTACHMENT_INDEX_FIXED = struct.Struct("<QQQQQ")
_METADATA_INDEX_FIXED = struct.Struct("<QQ")
_TWO_IDS = struct.Struct("<HH")


@dataclass(frozen=True)
class Schema:
    id: int
    name: str
    encoding: str
    data: bytes


@dataclass(frozen=True)
class Channel:
    id: int
    schema_id: int
    topic: str
    message_encoding: str
    metadata: dict[str, str]


@dataclass(frozen=True)
class Statistics:
    message_count: int
    schema_count: int
    channel_count: int
    attachment_count: int
    metadata_count: int
    chunk_count: int
    message_start_time: int
    message_end_time: int
    channel_message_counts: dict[int, int]


@dataclass(frozen=True)
class ChunkIndex:
    message_start_time: int
    message_end_time: int
    chunk_start_offset: int
    chunk_length: int
    message_index_offsets: dict[int, int]
    message_index_length: int
    compression: str
    compressed_size: int
    uncompressed_size: int


@dataclass(frozen=True)
class AttachmentIndex:
    offset: int
    length: int
    log_time: int
    create_time: int
    data_size: int
    name: str
    media_type: str


@dataclass(frozen=True)
class MetadataIndex:
    offset: int
    length: int
    name: str


@dataclass
class Summary:
    """What the summary section of an MCAP file indexes; ``profile`` is the Header's."""

    profile: str
    library: str
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    statistics: Statistics | None = None
    chunk_indexes: list[ChunkIndex] = field(default_factory=list)
    attachment_indexes: list[AttachmentIndex] = field(default_factory=list)
    metadata_indexes: list[MetadataIndex] = field(default_factory=list)


class _Fields:
    """Sequential reader of one record body's fields."""

    __slots__ = ("buf", "pos", "end")

    def __init__(self, buf: Any, start: int, end: int) -> None:
        self.buf, self.pos, self.end = buf, start, end

    def _take(self, n: int) -> int:
        at = self.pos
        if at + n > self.end:
            raise BagReadError(f"record field at byte {at} runs past the end of its record")
        self.pos = at + n
        return at

    def fixed(self, layout: struct.Struct) -> tuple[int, ...]:
        """Several fixed-size fields at once (``layout``: a little-endian struct)."""
        return layout.unpack_from(self.buf, self._take(layout.size))

    def u16(self) -> int:
        return int(_U16.unpack_from(self.buf, self._take(2))[0])

    def u32(self) -> int:
        return int(_U32.unpack_from(self.buf, self._take(4))[0])

    def u64(self) -> int:
        return int(_U64.unpack_from(self.buf, self._take(8))[0])

    def raw(self, n: int) -> bytes:
        at = self._take(n)
        return bytes(self.buf[at : at + n])

    def string(self) -> str:
        """A uint32-prefixed UTF-8 string (one call: a summary holds some twenty)."""
        at, end = self.pos, self.end
        if at + 4 > end:
            raise BagReadError(f"record field at byte {at} runs past the end of its record")
        (n,) = _U32.unpack_from(self.buf, at)
        stop = at + 4 + n
        if stop > end:
            raise BagReadError(f"record field at byte {at + 4} runs past the end of its record")
        self.pos = stop
        return bytes(self.buf[at + 4 : stop]).decode("utf-8")

    def str_map(self) -> dict[str, str]:
        size = self.u32()
        stop = self.pos + size
        if stop > self.end:
            raise BagReadError(f"map at byte {self.pos} runs past the end of its record")
        buf, pos, out = self.buf, self.pos, {}
        unpack = _U32.unpack_from
        while pos < stop:  # key, value: uint32-prefixed strings, read in one loop (metadata records hold dozens)
            if pos + 4 > stop:
                raise BagReadError(f"map entry at byte {pos} runs past the end of its map")
            (n,) = unpack(buf, pos)
            key_end = pos + 4 + n
            if key_end + 4 > stop:
                raise BagReadError(f"map entry at byte {pos} runs past the end of its map")
            (m,) = unpack(buf, key_end)
            end = key_end + 4 + m
            if end > stop:
                raise BagReadError(f"map entry at byte {pos} runs past the end of its map")
            out[bytes(buf[pos + 4 : key_end]).decode("utf-8")] = bytes(buf[key_end + 4 : end]).decode("utf-8")
            pos = end
        self.pos = pos
        return out

    def u16_u64_map(self) -> dict[int, int]:
        size = self.u32()
        if size % 10 or self.pos + size > self.end:
            raise BagReadError(f"uint16 -> uint64 map of {size} bytes at byte {self.pos} is malformed")
        at = self._take(size)
        pairs = struct.unpack_from("<" + "HQ" * (size // 10), self.buf, at)
        return dict(zip(pairs[::2], pairs[1::2], strict=True))


def _record(buf: Any, pos: int, end: int, expect: int | None = None) -> tuple[int, _Fields, int]:
    """``(opcode, fields of its body, offset after it)`` of the record at ``pos``."""
    if pos + 9 > end:
        raise BagReadError(f"record at byte {pos} is cut off")
    op, length = RECORD_HEAD.unpack_from(buf, pos)
    if pos + 9 + length > end:
        raise BagReadError(f"record at byte {pos} (opcode {op:#04x}) runs past the end of its section")
    if expect is not None and op != expect:
        raise BagReadError(f"record at byte {pos} has opcode {op:#04x}, expected {expect:#04x}")
    return op, _Fields(buf, pos + 9, pos + 9 + length), pos + 9 + length


def read_summary(buf: Any) -> Summary | None:
    """The Header and the summary section of the MCAP file in ``buf`` (bytes or a mapped file, magic checked
    by the caller); None when the footer points to no summary (a file written without one)."""
    size = len(buf)
    _op, header, _after = _record(buf, len(MAGIC), size, OP_HEADER)
    summary = Summary(profile=header.string(), library=header.string())
    footer_at = size - len(MAGIC) - FOOTER_SIZE
    _op, footer, _after = _record(buf, footer_at, size - len(MAGIC), OP_FOOTER)
    start, offsets_start, crc = footer.u64(), footer.u64(), footer.u32()
    if start == 0:
        return None
    if not len(MAGIC) < start <= footer_at or not (offsets_start == 0 or start <= offsets_start <= footer_at):
        raise BagReadError(f"footer points to a summary at byte {start} (offsets at {offsets_start}) outside "
                           f"the file's {size} bytes")
    if crc and crc32(memoryview(buf)[start : footer_at + 9 + 16]) != crc:
        raise BagReadError("summary CRC mismatch (corrupted summary section)")
    end = offsets_start or footer_at
    pos = start
    while pos < end:
        op, f, pos = _record(buf, pos, end)
        if op == OP_SCHEMA:
            sid, name, encoding = f.u16(), f.string(), f.string()
            summary.schemas[sid] = Schema(sid, name, encoding, f.raw(f.u32()))
        elif op == OP_CHANNEL:
            (cid, schema_id), topic, encoding = f.fixed(_TWO_IDS), f.string(), f.string()
            summary.channels[cid] = Channel(cid, schema_id, topic, encoding, f.str_map())
        elif op == OP_STATISTICS:
            n_msg, n_schema, n_channel, n_attachment, n_metadata, n_chunk, t_start, t_end = f.fixed(_STATISTICS_FIXED)
            summary.statistics = Statistics(n_msg, n_schema, n_channel, n_attachment, n_metadata, n_chunk, t_start,
                                            t_end, f.u16_u64_map())
        elif op == OP_CHUNK_INDEX:
            t_start, t_end, chunk_offset, chunk_length = f.fixed(_CHUNK_INDEX_HEAD)
            offsets, index_length, compression = f.u16_u64_map(), f.u64(), f.string()
            compressed, uncompressed = f.fixed(_CHUNK_INDEX_SIZES)
            summary.chunk_indexes.append(ChunkIndex(t_start, t_end, chunk_offset, chunk_length, offsets, index_length,
                                                    compression, compressed, uncompressed))
        elif op == OP_ATTACHMENT_INDEX:
            offset, length, log_time, create_time, data_size = f.fixed(_ATTACHMENT_INDEX_FIXED)
            summary.attachment_indexes.append(AttachmentIndex(offset, length, log_time, create_time, data_size,
                                                              f.string(), f.string()))
        elif op == OP_METADATA_INDEX:
            offset, length = f.fixed(_METADATA_INDEX_FIXED)
            summary.metadata_indexes.append(MetadataIndex(offset, length, f.string()))
    return summary


def read_metadata_record(buf: Any, index: MetadataIndex) -> tuple[str, dict[str, str]]:
    """``(name, key -> value)`` of the Metadata record a Metadata Index points to."""
    _op, f, _after = _record(buf, index.offset, min(len(buf), index.offset + index.length), OP_METADATA)
    return f.string(), f.str_map()


def read_attachment(buf: Any, index: AttachmentIndex) -> tuple[str, bytes]:
    """``(name, data)`` of the Attachment record an Attachment Index points to, its CRC checked."""
    _op, f, _after = _record(buf, index.offset, min(len(buf), index.offset + index.length), OP_ATTACHMENT)
    body_start = f.pos
    _log_time, _create_time = f.u64(), f.u64()
    name, _media_type = f.string(), f.string()
    data = f.raw(f.u64())
    crc_at = f.pos
    crc = f.u32()
    if crc and crc32(memoryview(buf)[body_start:crc_at]) != crc:
        raise BagReadError(f"attachment {name!r}: CRC mismatch (corrupted attachment)")
    return name, data
