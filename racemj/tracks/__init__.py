"""Race tracks: waypoints, gates with side poles, laps, start pose; loading, validation, plots."""

from .track import (
    DEFAULT_GATE,
    GATE_COLS,
    GATE_CX,
    GATE_CY,
    GATE_CZ,
    GATE_HAS,
    GATE_HEIGHT,
    GATE_WIDTH,
    GATE_YAW,
    MIN_SEGMENT_M,
    POLE_CLEARANCE_M,
    Gate,
    Track,
    load_track,
    track_from_dict,
    track_names,
)

__all__ = [
    "DEFAULT_GATE", "GATE_COLS", "GATE_CX", "GATE_CY", "GATE_CZ", "GATE_HAS", "GATE_HEIGHT", "GATE_WIDTH",
    "GATE_YAW", "MIN_SEGMENT_M", "POLE_CLEARANCE_M", "Gate", "Track", "load_track", "plot_track",
    "track_from_dict", "track_names",
]


def __getattr__(name: str):
    # matplotlib is imported only when a plot is asked for, so simulation workers stay light.
    if name == "plot_track":
        from .plot import plot_track

        return plot_track
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
