"""Debian's chromium, headless, driven by Playwright, and the panel's screenshots.

Shared by the browser test (panel_e2e.py) and the picture of the README
(scripts/panel-picture.py, run by scripts/refresh-panel-picture.sh), so that the picture is
taken the way the test takes its screenshots. Playwright never downloads a browser here: it
launches /usr/bin/chromium, which scripts/bootstrap.sh installs.
"""

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--no-first-run"]
# The browser test's window: wide enough for the arena beside the robot's properties.
VIEWPORT = {"width": 1280, "height": 1000}


def launch_chromium(playwright):
    """Debian's chromium, headless; never one of Playwright's own."""
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)


def new_panel_context(browser, viewport=None):
    """A browser context with the panel's window size (VIEWPORT unless one is given)."""
    return browser.new_context(viewport=viewport or VIEWPORT)


def screenshot(page, path, full_page=True):
    """Saves the page as a PNG at path: the whole page, or only the window with full_page=False."""
    page.screenshot(path=path, full_page=full_page)
    return path
