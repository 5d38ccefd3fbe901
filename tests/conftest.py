"""Session-wide test fixtures: one Ray for the whole test session."""

from __future__ import annotations

import os

import pytest

import backend_jobs

RAY_MISSING = "Ray is not installed (pip install -c constraints.txt -e '.[cluster]')"


@pytest.fixture(scope="session")
def ray_session():
    """One Ray for the whole session: the cluster at ``RAY_ADDRESS`` if set, else a local instance of 2 CPUs."""
    ray = pytest.importorskip("ray", reason=RAY_MISSING)
    from ray import cloudpickle

    # Ray workers cannot import the tests' job module: its functions travel by value
    cloudpickle.register_pickle_by_value(backend_jobs)
    started = not ray.is_initialized()
    if started:
        address = os.environ.get("RAY_ADDRESS")
        os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 **({} if address else {"num_cpus": 2, "_node_ip_address": "127.0.0.1"}))
    yield ray
    if started:
        ray.shutdown()

