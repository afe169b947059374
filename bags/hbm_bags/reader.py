"""Read a rig bag (rosbag2 directory or a single ``.mcap``) without ROS: raw CDR, decoded messages,
MCAP metadata records and attachments.

Decoding uses the rosbags typestore: every type is registered from the ``ros2msg`` schema text
stored in the bag itself, so no ROS build (and no hbm_msgs install) is needed to read a bag.
Library exceptions (mcap, zstd, lz4, struct, rosbags) are turned into :class:`BagReadError`
subclasses that name the file.
"""

from __future__ import annotations

import mmap
import os
import stat
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO, Any, NamedTuple, cast

from .errors import BagError, BagReadError, ForeignBagError, MissingTypeError
from .mcap_chunks import iter_chunk_messages
from .mcap_summary import MAGIC, read_attachment, read_metadata_record, read_summary
from .metadata import BagInfo, TopicInfo, read_metadata

HBM_PACKAGE = "hbm_msgs/"
# rosbags typestores (with their generated deserializers) by (type, schema text): building one parses
# the schema and compiles code, so bags with the same schemas share it within a process
_STORE_CACHE: dict[tuple[str, str], Any] = {}


class RawMessage(NamedTuple):
    """One stored message: topic, ``pkg/msg/Type``, log and publish time (ns), CDR bytes (an immutable record;
    a named tuple because a bag read makes one per message: 0.27 against a frozen dataclass's 0.67 us, hot)."""

    topic: str
    msgtype: str
    log_time_ns: int
    publish_time_ns: int
    data: bytes | memoryview


def resolve_bag(path: str | Path) -> tuple[Path | None, Path, BagInfo | None]:
    """``(bag_dir or None, mcap_file, metadata or None)`` for a bag directory or an ``.mcap`` path."""
    path = Path(path)
    try:
        mode = os.stat(path).st_mode
    except OSError:
        raise BagReadError("no such bag (neither a directory nor an .mcap file)", path) from None
    if stat.S_ISREG(mode):
        return None, path, None
    meta = path / "metadata.yaml"
    if os.path.isfile(meta):
        info = read_metadata(meta)
        if info.storage_identifier != "mcap":
            raise BagReadError(f"storage_identifier is {info.storage_identifier!r}, only 'mcap' is read", meta)
        if len(info.relative_file_paths) != 1:
            raise BagReadError(f"bag has {len(info.relative_file_paths)} files; one .mcap file expected", meta)
        mcap = path / info.relative_file_paths[0]
        if not os.path.isfile(mcap):
            raise BagReadError(f"metadata.yaml lists {mcap.name}, which does not exist", path)
        return path, mcap, info
    candidates = sorted(p for p in path.glob("*.mcap") if p.is_file())
    if len(candidates) == 1:
        return path, candidates[0], None
    if not candidates:
        raise BagReadError("directory has neither metadata.yaml nor an .mcap file", path)
    raise BagReadError(f"directory has no metadata.yaml and {len(candidates)} .mcap files", path)


def _referenced(desc: Any) -> list[str]:
    """Message type names a rosbags field description refers to (NAME nodes, also inside arrays)."""
    kind, rest = desc
    if int(kind) == 2:  # Nodetype.NAME
        return [rest]
    if int(kind) in (3, 4):  # ARRAY, SEQUENCE: ((inner), size)
        return _referenced(rest[0])
    return []


def _wrap(exc: Exception, path: Path, what: str) -> BagReadError:
    if isinstance(exc, BagError):
        if exc.path is None:  # raised by a record parser, which does not know the file
            return BagReadError(f"{what}: {exc}", path)
        return exc  # type: ignore[return-value]
    detail = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return BagReadError(f"{what}: {type(exc).__name__}{': ' + detail if detail else ''}", path)


class BagReader:
    """Open a bag for reading. ``BagReader(path)`` validates the MCAP header, footer and summary.

    Raises :class:`BagReadError` for a missing, truncated or corrupted file (a recording that was
    killed has no summary: run ``python -m hbm_bags.recover <bag>``), :class:`ForeignBagError` for a
    bag without hbm_msgs topics (unless ``require_hbm=False``).
    """

    def __init__(self, path: str | Path, *, require_hbm: bool = True) -> None:
        self.path = Path(path)
        self.bag_dir, self.mcap_path, self.info = resolve_bag(self.path)
        self._map: mmap.mmap | None = None
        try:
            # the file is mapped, not read: chunks are then read in place from the page cache (a read() copies
            # the file into fresh memory first, which cost more than the rest of the chunk walk); the mapping
            # holds the file, so its descriptor is closed at once
            fd = os.open(self.mcap_path, os.O_RDONLY)  # not inherited by child processes (PEP 446)
            try:
                size = os.fstat(fd).st_size
                if size:
                    self._map = mmap.mmap(fd, 0, access=mmap.ACCESS_READ)
            finally:
                os.close(fd)
        except (OSError, ValueError) as exc:
            raise BagReadError(f"cannot read: {getattr(exc, 'strerror', None) or exc}", self.mcap_path) from None
        head = self._map[:8] if self._map is not None else b""
        tail = self._map[size - 8 :] if self._map is not None and size >= 8 else b""
        if size < 8 or head != MAGIC:
            self.close()
            raise BagReadError("not an MCAP file (bad magic at the start)", self.mcap_path)
        if tail != MAGIC:
            self.close()
            raise BagReadError(
                "MCAP file is truncated (no footer magic at the end): the recording was interrupted; "
                f"rebuild it with `python -m hbm_bags.recover {self.path}`",
                self.mcap_path,
            )
        try:
            summary = read_summary(self._mapped())
        except Exception as exc:  # BagReadError from the record checks, struct / unicode errors of damaged bytes
            self.close()
            detail = f"{type(exc).__name__}: {exc}" if not isinstance(exc, BagError) else str(exc)
            raise BagReadError(f"corrupted MCAP header/summary: {detail}", self.mcap_path) from None
        if summary is not None and summary.profile != "ros2":
            self.close()
            raise ForeignBagError(f"MCAP profile is {summary.profile!r}, not 'ros2'", self.mcap_path)
        if summary is None:
            self.close()
            raise BagReadError(
                f"MCAP file has no summary; rebuild it with `python -m hbm_bags.recover {self.path}`",
                self.mcap_path,
            )
        self._summary = summary
        self.topics: dict[str, TopicInfo] = {}
        for cid, ch in sorted(summary.channels.items()):
            schema = summary.schemas.get(ch.schema_id)
            self.topics[ch.topic] = TopicInfo(
                ch.topic, schema.name if schema else "", [], ch.metadata.get("topic_type_hash", ""),
                int(summary.statistics.channel_message_counts.get(cid, 0)) if summary.statistics else 0,
                ch.message_encoding,
            )
            if self.info is not None:
                for t in self.info.topics:
                    if t.name == ch.topic:
                        self.topics[ch.topic].offered_qos_profiles = list(t.offered_qos_profiles)
            if not self.topics[ch.topic].offered_qos_profiles and ch.metadata.get("offered_qos_profiles"):
                import yaml

                try:
                    self.topics[ch.topic].offered_qos_profiles = list(
                        yaml.safe_load(ch.metadata["offered_qos_profiles"]) or [])
                except yaml.YAMLError:
                    pass
        if require_hbm and not any(t.type.startswith(HBM_PACKAGE) for t in self.topics.values()):
            self.close()
            raise ForeignBagError(
                "bag holds no hbm_msgs topics (topics: "
                + (", ".join(f"{t.name} [{t.type}]" for t in self.topics.values()) or "none")
                + "); not a recording of this rig",
                self.mcap_path,
            )
        self._stores: dict[str, Any] = {}
        self._topic_of = {cid: ch.topic for cid, ch in summary.channels.items()}

    def _mapped(self) -> mmap.mmap:
        if self._map is None:
            raise BagReadError("bag is closed", self.mcap_path)
        return self._map

    def close(self) -> None:
        """Close the MCAP file (also on garbage collection)."""
        mapped = getattr(self, "_map", None)
        if mapped is not None:
            self._map = None
            try:
                mapped.close()
            except BufferError:  # payload views (messages(copy=False)) still point into it: unmapped with them
                pass

    def __enter__(self) -> BagReader:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        self.close()

    # -- raw access ----------------------------------------------------------------------------
    @property
    def message_count(self) -> int:
        st = self._summary.statistics
        return int(st.message_count) if st else 0

    def messages(self, topics: Iterable[str] | None = None, *, copy: bool = True) -> Iterator[RawMessage]:
        """Messages in log-time order (ties in file order), optionally only of ``topics``.

        ``copy=False``: ``data`` is a read-only memoryview into the chunk instead of its own bytes (no copy of
        the payload; the view keeps the chunk in memory while it is referenced).
        """
        wanted = None if topics is None else set(topics)
        if not self._summary.chunk_indexes:  # an MCAP file without a chunk index (not written by this rig)
            yield from self._library_messages(wanted)
            return
        # a chunk's message index names its channels; a chunk written without one is read in any case
        chunks = [c for c in self._summary.chunk_indexes
                  if wanted is None or not c.message_index_offsets
                  or any(self._topic_of.get(cid) in wanted for cid in c.message_index_offsets)]
        mapped = self._mapped()
        try:
            yield from iter_chunk_messages(mapped, chunks, self._summary, wanted, copy=copy)
        except BagError as exc:
            raise BagReadError(str(exc), self.mcap_path) from None
        except Exception as exc:
            raise _wrap(exc, self.mcap_path, "corrupted chunk while reading messages") from None

    def _library_messages(self, wanted: set[str] | None) -> Iterator[RawMessage]:
        """The mcap library's own message iterator (it reads files that have no chunk index)."""
        from mcap.reader import SeekingReader

        try:
            mapped = self._mapped()
            mapped.seek(0)  # the reader checks the magic where the stream stands
            reader = SeekingReader(cast(IO[bytes], mapped), validate_crcs=True)  # read, seek, tell suffice
            for schema, channel, msg in reader.iter_messages(
                    topics=None if wanted is None else sorted(wanted), log_time_order=True):
                yield RawMessage(channel.topic, schema.name if schema else "", msg.log_time,
                                 msg.publish_time, bytes(msg.data))
        except BagError:
            raise
        except Exception as exc:
            raise _wrap(exc, self.mcap_path, "corrupted chunk while reading messages") from None

    def metadata_records(self) -> dict[str, dict[str, str]]:
        """MCAP metadata records by name (``hbm_run``, ``hbm_versions``, ``rosbag2``, ...)."""
        try:
            return dict(read_metadata_record(self._mapped(), index) for index in self._summary.metadata_indexes)
        except Exception as exc:
            raise _wrap(exc, self.mcap_path, "corrupted metadata record") from None

    def attachments(self) -> dict[str, bytes]:
        """MCAP attachments by name (load case / subject YAML files)."""
        try:
            return dict(read_attachment(self._mapped(), index) for index in self._summary.attachment_indexes)
        except Exception as exc:
            raise _wrap(exc, self.mcap_path, "corrupted attachment") from None

    def schema_text(self, msgtype: str) -> str:
        """The ``ros2msg`` schema text stored for ``msgtype``."""
        for schema in self._summary.schemas.values():
            if schema.name == msgtype:
                if schema.encoding != "ros2msg":
                    raise MissingTypeError(f"schema of {msgtype} has encoding {schema.encoding!r}, "
                                           "not 'ros2msg'", self.mcap_path)
                return bytes(schema.data).decode("utf-8")
        raise MissingTypeError(f"bag has no schema for {msgtype}", self.mcap_path)

    # -- decoding --------------------------------------------------------------------------------
    def _register(self, msgtype: str) -> None:
        text = self.schema_text(msgtype)
        if not text.strip():
            raise MissingTypeError(f"schema of {msgtype} is empty", self.mcap_path)
        cached = _STORE_CACHE.get((msgtype, text))
        if cached is not None:
            self._stores[msgtype] = cached
            return
        from rosbags.typesys import Stores, get_types_from_msg, get_typestore

        store = get_typestore(Stores.EMPTY)
        try:
            types = get_types_from_msg(text, msgtype)
        except Exception as exc:
            raise MissingTypeError(
                f"cannot build type {msgtype} from its schema: {type(exc).__name__}: {exc}", self.mcap_path
            ) from None
        known = set(types)
        for name, (_consts, fields) in types.items():
            for field_name, desc in fields:
                for ref in _referenced(desc):
                    if ref not in known:
                        raise MissingTypeError(
                            f"schema of {msgtype}: field {name}.{field_name} uses {ref}, which has no "
                            "definition in the bag", self.mcap_path)
        store.register(types)
        _STORE_CACHE[(msgtype, text)] = store
        self._stores[msgtype] = store

    def decode(self, msg: RawMessage) -> Any:
        """Decode one message with rosbags (types registered from the bag's own schemas)."""
        if msg.msgtype not in self._stores:
            self._register(msg.msgtype)
        try:
            return self._stores[msg.msgtype].deserialize_cdr(msg.data, msg.msgtype)
        except Exception as exc:
            raise BagReadError(
                f"message on {msg.topic} at log time {msg.log_time_ns} ns does not decode as "
                f"{msg.msgtype}: {type(exc).__name__}: {exc}", self.mcap_path
            ) from None
