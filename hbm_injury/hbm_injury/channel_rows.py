"""ChannelRows: a run's channels as the rows of one 2-D float64 table, read as a mapping code -> samples.

``evaluate`` takes any mapping of 1-D arrays and checks each one; a ChannelRows was checked once when it was made
(one table, one length, unique codes), so evaluate reads its rows without stacking or checking them again.
hbm_bags.load_run returns a run's channels in this form.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence

import numpy as np

from .errors import InvalidSignalError


class ChannelRows(Mapping[str, np.ndarray]):
    """Mapping code -> row ``table[k]`` (a view, SI samples) of the C-contiguous float64 (channels, n) `table`,
    ``codes[k]`` naming row k. Read-only as a mapping; the rows are views of `table`, not copies, each made when it
    is first asked for (evaluate reads the table's rows by number and needs none of them)."""

    __slots__ = ("table", "row", "_views")

    def __init__(self, table: np.ndarray, codes: Sequence[str]) -> None:
        if not (isinstance(table, np.ndarray) and table.ndim == 2 and table.dtype == np.float64
                and table.flags.c_contiguous):
            raise InvalidSignalError("ChannelRows needs a C-contiguous 2-D float64 table, got "
                                     f"{type(table).__name__} {getattr(table, 'shape', '')} "
                                     f"{getattr(table, 'dtype', '')}")
        names = list(codes) if all(type(c) is str for c in codes) else [str(c) for c in codes]
        if len(names) != table.shape[0]:
            raise InvalidSignalError(f"ChannelRows: {len(names)} codes for a table of {table.shape[0]} rows")
        if len(set(names)) != len(names):
            dupes = sorted({c for c in names if names.count(c) > 1})
            raise InvalidSignalError(f"ChannelRows: codes named more than once: {dupes}")
        self.table = table
        self.row: dict[str, int] = dict(zip(names, range(len(names)), strict=True))
        self._views: dict[str, np.ndarray] = {}  # code -> row view, filled as rows are asked for

    @property
    def n_samples(self) -> int:
        return int(self.table.shape[1])

    def arrays(self) -> dict[str, np.ndarray]:
        """A new dict code -> row view."""
        return {code: self[code] for code in self.row}

    def __getitem__(self, code: str) -> np.ndarray:
        view = self._views.get(code)
        if view is None:
            view = self._views[code] = self.table[self.row[code]]  # KeyError for a code not in the table
        return view

    def __iter__(self) -> Iterator[str]:
        return iter(self.row)

    def __len__(self) -> int:
        return len(self.row)

    def __contains__(self, code: object) -> bool:
        return code in self.row

    def __repr__(self) -> str:
        return f"ChannelRows({len(self.row)} channels x {self.table.shape[1]} samples)"


def is_channel_rows(channels: Mapping[str, object]) -> bool:
    """Whether `channels` is a ChannelRows (exactly: a subclass could change what its rows are)."""
    return type(channels) is ChannelRows
