"""Seeing a lap in the rerun viewer: a runner observer that logs the track, the drone and its series."""

from .rerun_log import RerunObserver, replay

__all__ = ["RerunObserver", "replay"]
