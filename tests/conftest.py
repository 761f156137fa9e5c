"""Shared pytest set-up: the browser tests need Debian's Chromium.

A test marked ``browser`` runs only when the Chromium binary exists (``/usr/bin/chromium``,
installed by ``make browser-deps``; the path can be overridden for the tests alone with
``TRACTORLIB_CHROMIUM``). When it is missing the test is **skipped** with the reason on a
developer's machine, and **fails** under ``CI=true`` (a CI run must not pass by skipping).
The check runs before any fixture, so a skipped test builds no book and starts no server.
"""

from __future__ import annotations

import os

import pytest
from book_helpers import chromium_missing_reason


def chromium_required() -> bool:
    """True under CI (``CI=true``, as GitHub Actions, GitLab CI and ``.ci/run`` set it)."""
    return os.environ.get("CI", "").strip().lower() in {"true", "1", "yes"}


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item: pytest.Item) -> None:
    if item.get_closest_marker("browser") is None:
        return
    reason = chromium_missing_reason()
    if reason is None:
        return
    if chromium_required():
        pytest.fail(f"{reason} [CI=true: the browser tests must run in CI]", pytrace=False)
    pytest.skip(reason)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Timing targets are opt-in: a ``benchmark`` test runs only when ``-m`` names the
    marker (``pytest -m benchmark``, ``make bench``), never in ``make test`` or ``make
    check``, whose results must not depend on how busy the machine is."""
    if "benchmark" in (config.option.markexpr or ""):
        return
    timed = [item for item in items if item.get_closest_marker("benchmark") is not None]
    if timed:
        config.hook.pytest_deselected(items=timed)
        items[:] = [item for item in items if item.get_closest_marker("benchmark") is None]
