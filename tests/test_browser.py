"""The built book in headless Chromium with the network off: math typeset, animations play.

Nothing (table, formula, output, image, video) reaches past the text column: wide
content wraps or scrolls inside it (``book/_static/book.css``).

Needs Debian's chromium (``apt-get install -y chromium``) and the Playwright Python
package; the pages are opened from ``file://`` and every request to anything but a
local file (or an inline ``data:``/``blob:`` URL) is blocked and recorded. A screenshot
of each chapter (JPEG, its top 30 000 px at half resolution) goes to
``_build/screenshots/``.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from _book import CHAPTERS, ROOT, BookBuild

pytestmark = pytest.mark.slow

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
if not Path(CHROMIUM).exists():
    pytest.skip("chromium is not installed: apt-get install -y chromium", allow_module_level=True)
sync_api = pytest.importorskip("playwright.sync_api", reason="pip install playwright")

SCREENSHOTS = ROOT / "_build" / "screenshots"
#: A screenshot shows at most this much of a page from its top (the chapters are shorter;
#: the API reference is 100 000 px tall, 20 s to capture whole). The checks below cover
#: every page whole.
SHOT_HEIGHT = 30_000
LOCAL = ("file:", "data:", "blob:")


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as playwright:
        chromium = playwright.chromium.launch(
            executable_path=CHROMIUM,
            args=["--no-sandbox", "--disable-gpu", "--disable-background-networking"],
        )
        yield chromium
        chromium.close()


@pytest.fixture(scope="module")
def open_page(browser, book: BookBuild):
    """Open a chapter offline, once for all the tests here: its (page, blocked requests,
    JavaScript errors). Each page records what it tried to fetch from the network."""
    # Half the device pixels: the layout (CSS pixels, which the checks measure) is that of
    # a 1280 px window, and the screenshots, 640 px wide, take 40 % less time to encode.
    context = browser.new_context(viewport={"width": 1280, "height": 900}, device_scale_factor=0.5)
    opened: dict[str, tuple] = {}

    def opener(chapter: str):
        if chapter not in opened:
            page = context.new_page()
            blocked: list[str] = []
            errors: list[str] = []

            def route(request_route) -> None:
                url = request_route.request.url
                if url.startswith(LOCAL):
                    request_route.continue_()
                else:
                    blocked.append(url)
                    request_route.abort()

            page.route("**/*", route)
            page.on("pageerror", lambda exc: errors.append(str(exc)))
            page.goto(book.page(chapter).as_uri(), wait_until="load")
            opened[chapter] = (page, blocked, errors)
        return opened[chapter]

    yield opener
    context.close()


#: Tables, formulas, outputs, images and videos whose right edge is past the text column.
PAST_THE_COLUMN = """() => {
  const main = document.querySelector('main .bd-article') || document.querySelector('main');
  const right = main.getBoundingClientRect().right + 1;
  const found = [];
  const kinds = 'table, mjx-container, .cell_output, img, video, pre';
  for (const el of main.querySelectorAll(kinds)) {
    const box = el.getBoundingClientRect();
    if (box.width > 0 && box.right > right) {
      const over = Math.round(box.right - right);
      found.push(`${el.tagName} ${over} px: ${el.textContent.slice(0, 60)}`);
    }
  }
  return found;
}"""


def _typeset(page) -> None:
    page.wait_for_function(
        "() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=30_000
    )
    page.evaluate("() => MathJax.startup.promise")


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_math_typeset_offline(open_page, book: BookBuild, chapter: str) -> None:
    if not book.offline_mathjax:
        pytest.skip("MathJax is not vendored (npm missing: apt-get install -y npm)")
    page, blocked, errors = open_page(chapter)
    if page.locator("script[src*='tex-mml-chtml']").count():
        _typeset(page)
    math = page.locator("mjx-container").count()
    raw = page.locator("main").inner_text()
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    height = min(page.evaluate("() => document.documentElement.scrollHeight"), SHOT_HEIGHT)
    clip = {"x": 0, "y": 0, "width": 1280, "height": height}
    shot = SCREENSHOTS / f"{chapter}.jpg"  # JPEG: half PNG's encoding time on long pages
    page.screenshot(path=str(shot), full_page=True, clip=clip, type="jpeg", quality=85)
    assert not blocked, f"{chapter} tried the network: {blocked}"
    assert not errors, f"{chapter}: JavaScript errors {errors}"
    if chapter != "api":
        assert math > 0, f"{chapter}: no typeset math"
    for tex in ("$$", "\\(", "\\[", "\\frac", "\\dot", "\\displaystyle"):
        assert tex not in raw, f"{chapter}: raw TeX {tex!r} left on the page"
    failed = page.evaluate("() => document.querySelectorAll('mjx-merror').length")
    assert failed == 0, f"{chapter}: {failed} formulas MathJax could not typeset"
    past = page.evaluate(PAST_THE_COLUMN)
    assert not past, f"{chapter}: past the text column: {past[:5]}"


@pytest.mark.parametrize("chapter", ["free", "resonance"])
def test_animation_plays(open_page, chapter: str) -> None:
    page, blocked, _ = open_page(chapter)
    video = page.locator("video").first
    video.scroll_into_view_if_needed()
    page.wait_for_function(
        "() => { const v = document.querySelector('video'); return v && v.readyState >= 2; }",
        timeout=30_000,
    )
    start = page.evaluate("() => document.querySelector('video').currentTime")
    page.evaluate(
        "() => { const v = document.querySelector('video'); v.muted = true; return v.play(); }"
    )
    page.wait_for_function(
        f"() => document.querySelector('video').currentTime > {start} + 0.3", timeout=30_000
    )
    duration = page.evaluate("() => document.querySelector('video').duration")
    assert duration > 1, duration
    assert not blocked, blocked
