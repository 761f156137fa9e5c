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


@pytest.fixture(scope="module")
def book():
    """The built HTML book (``book/_build/html``), rebuilt with ``make book`` when it is older
    than its sources; the build must succeed (Sphinx warnings are errors).
    ``TRACTORLIB_BOOK_AS_IS=1`` takes the built book as it is (while sources change under a
    long test session)."""
    from book_helpers import HTML, book_is_stale, build_book

    if book_is_stale() and not os.environ.get("TRACTORLIB_BOOK_AS_IS"):
        result = build_book()
        assert result.returncode == 0, (
            "`make book` failed (Sphinx warnings are errors):\n"
            + "\n".join((result.stdout + result.stderr).splitlines()[-60:])
        )
        assert not book_is_stale(), "the book is still older than its sources after `make book`"
    return HTML


@pytest.fixture(scope="module")
def browser():
    """Debian's headless Chromium through Playwright, one per test module (this conftest
    has already skipped, or under CI=true failed, the browser tests when it is missing)."""
    from book_helpers import open_browser
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = open_browser(playwright)
        yield chromium
        chromium.close()
