"""Real-browser test: every slider notebook, in JupyterLab, in headless Chromium.

Uses Debian's chromium (``apt-get install chromium``, done by ``.ci/run``)
through the ``playwright`` package with ``executable_path``; it never runs
``playwright install``. A fresh JupyterLab serves a temporary copy of the
notebooks on 127.0.0.1 without a token and is stopped by its own PID. For
each notebook: clear outputs, run all cells, move the explorer's first
slider one step with the keyboard, and check that both the figure (the
image data) and the printed summary changed. Screenshots of a failure go
to ``.browser-screenshots/``; with ``ANTPATH_SCREENSHOTS=1`` every notebook
leaves one there after its slider moved, to look at what a student sees.
"""
from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = Path(os.environ.get("ANTPATH_CHROMIUM", "/usr/bin/chromium"))
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
SLIDER_NOTEBOOKS = ["00_start_here.ipynb", "01_grids_and_scenes.ipynb", "02_aco_theory.ipynb",
                    "03_saco_vs_sacodm.ipynb", "04_msac_scout_ants.ipynb", "05_rna_navigation.ipynb"]
SHOTS = ROOT / ".browser-screenshots"

if not CHROMIUM.exists() and os.environ.get("ANTPATH_REQUIRE_BROWSER"):
    raise RuntimeError(f"ANTPATH_REQUIRE_BROWSER is set but {CHROMIUM} is missing: apt-get install chromium")
if not CHROMIUM.exists():
    pytest.skip(f"{CHROMIUM} not found: install Debian's chromium (apt-get install chromium) "
                "to run the browser test; .ci/run does", allow_module_level=True)
sync_api = pytest.importorskip("playwright.sync_api", reason="the playwright package is not installed")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """A fresh JupyterLab on a temporary copy of the notebooks; yields its URL."""
    work = tmp_path_factory.mktemp("lab")
    shutil.copytree(ROOT / "notebooks", work / "notebooks")
    port = _free_port()
    env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(work / "runtime"), JUPYTER_CONFIG_DIR=str(work / "config"),
               JUPYTERLAB_WORKSPACES_DIR=str(work / "workspaces"))
    log = open(work / "lab.log", "w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "jupyterlab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
         "--ServerApp.token=", "--ServerApp.password=", "--allow-root",
         f"--ServerApp.root_dir={work / 'notebooks'}", "--LabApp.news_url=None"],
        cwd=work / "notebooks", env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 90
    while True:
        try:
            with urllib.request.urlopen(f"{url}/api/status", timeout=2) as r:
                if r.status == 200:
                    break
        except OSError:
            pass
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"JupyterLab did not start; see {work / 'lab.log'}")
        time.sleep(0.5)
    yield url
    proc.terminate()            # its own PID: not a shell's
    try:
        proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()
    log.close()


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=FLAGS, headless=True)
        yield b
        b.close()


def _menu(page, top: str, item: str) -> None:
    page.locator(".lm-MenuBar-itemLabel", has_text=top).first.click()
    page.locator(".lm-Menu-itemLabel", has_text=item).first.click()


@pytest.mark.parametrize("name", SLIDER_NOTEBOOKS)
def test_slider_redraws_figure_and_number(lab, browser, name):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    expect = sync_api.expect
    try:
        # a workspace of its own, reset, so only this notebook is open
        page.goto(f"{lab}/lab/workspaces/{Path(name).stem}/tree/{name}?reset", timeout=60_000)
        page.wait_for_selector('.jp-Notebook-ExecutionIndicator[data-status="idle"]', timeout=120_000)
        no_news = page.get_by_role("button", name="No", exact=True)
        if no_news.count():
            no_news.first.click()
        _menu(page, "Edit", "Clear Outputs of All Cells")
        _menu(page, "Run", "Run All Cells")
        panel = page.locator(".jp-NotebookPanel:visible")
        image = panel.locator(".widget-output img").first
        expect(image).to_be_visible(timeout=240_000)
        page.wait_for_selector('.jp-Notebook-ExecutionIndicator[data-status="idle"]', timeout=240_000)
        text = panel.locator(".widget-output pre").first
        expect(text).not_to_be_empty(timeout=60_000)
        src_before, text_before = image.get_attribute("src"), text.inner_text()
        handle = panel.locator(".widget-slider .noUi-handle").first
        handle.scroll_into_view_if_needed()
        handle.focus()
        page.keyboard.press("ArrowRight")
        page.wait_for_function(
            "([before]) => { const p = [...document.querySelectorAll('.jp-NotebookPanel')]"
            ".find(e => !e.classList.contains('lm-mod-hidden'));"
            " const img = p && p.querySelector('.widget-output img');"
            " return img && img.getAttribute('src') !== before; }", arg=[src_before], timeout=60_000)
        expect(text).not_to_have_text(text_before, timeout=60_000)
        assert image.get_attribute("src") != src_before
        if os.environ.get("ANTPATH_SCREENSHOTS"):           # to look at what a student sees
            SHOTS.mkdir(exist_ok=True)
            image.scroll_into_view_if_needed()
            page.screenshot(path=str(SHOTS / f"{name}.after-slider.png"))
    except Exception:
        SHOTS.mkdir(exist_ok=True)
        page.screenshot(path=str(SHOTS / f"{name}.png"), full_page=True)
        raise
    finally:
        page.close()
