"""Shared pytest configuration."""

import os

from hypothesis import HealthCheck, settings

# A fixed example budget keeps CI time bounded and reproducible.
settings.register_profile("ci", max_examples=200, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", max_examples=200, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

# Fixtures of the browser tests (tests/browser.py): one live server and one Chromium per
# session, a new page per test.
from tests.browser import browser, browser_context, live_server, page  # noqa: E402, F401
