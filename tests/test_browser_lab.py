"""Real browser: JupyterLab + headless Chromium run the 14.4 notebook and move a slider.

JupyterLab is started on 127.0.0.1 (free port, random token, no browser) with its root in
a temporary copy of the notebook; Debian's Chromium (``/usr/bin/chromium``, installed by
``make browser-deps``) is driven through Playwright. The test opens
``notebooks/14-04-static-forces.ipynb``, runs all cells, checks that no cell failed and
that the drawbar app (``tractorlib.widgets.drawbar_app``) rendered its figure, then moves
the drawbar-pull slider with the keyboard and checks that the slider value and the figure
image both changed. Screenshots go to ``tests/artifacts/`` (git-ignored).
"""

import shutil
from pathlib import Path

import pytest
from lab_helpers import LabServer, launch_chromium

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "notebooks" / "14-04-static-forces.ipynb"
ARTIFACTS = ROOT / "tests" / "artifacts"
APP = ".tractorlib-app-drawbar"
TIMEOUT = 180_000  # ms: generous, the machine may be busy


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    root = tmp_path_factory.mktemp("lab-root")
    shutil.copy(NOTEBOOK, root / NOTEBOOK.name)
    server = LabServer(root, tmp_path_factory.mktemp("lab-work"))
    server.start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def page(lab):
    from playwright.sync_api import sync_playwright

    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        browser = launch_chromium(p)
        try:
            context = browser.new_context(viewport={"width": 1400, "height": 1000})
            pg = context.new_page()
            pg.set_default_timeout(TIMEOUT)
            yield pg
            context.close()
        finally:
            browser.close()


def _kernel_idle(page):
    return page.evaluate("""() => {
        const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
        const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
        return k ? k.status : null; }""")


def _image_src(page):
    return page.eval_on_selector(f"{APP} img.tractorlib-figure", "img => img.src")


def test_lab_runs_notebook_and_slider_changes_image(lab, page):
    page.goto(lab.lab_url(NOTEBOOK.name))
    page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell")
    page.wait_for_function(
        "() => window.jupyterapp && window.jupyterapp.shell.currentWidget "
        "&& window.jupyterapp.shell.currentWidget.sessionContext"
    )
    # a kernel-choice dialog appears only if the notebook's kernel is unknown: accept it
    dlg = page.locator(".jp-Dialog .jp-mod-accept")
    if dlg.count():
        dlg.first.click()
    page.wait_for_function("""() => { const w = window.jupyterapp.shell.currentWidget;
        const s = w.sessionContext.session; return s && s.kernel && s.kernel.status === 'idle'; }""")
    page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")

    # the app renders its figure as a PNG image (the last cells' outputs)
    page.wait_for_selector(f"{APP} img.tractorlib-figure", state="visible")
    page.wait_for_function(f"""() => {{ const i = document.querySelector('{APP} img.tractorlib-figure');
        return i && i.complete && i.naturalWidth > 300; }}""")
    # wait for every cell to finish: kernel idle and no cell still queued ("[*]")
    page.wait_for_function("""() => {
        const w = window.jupyterapp.shell.currentWidget;
        const k = w.sessionContext.session.kernel;
        const busy = [...document.querySelectorAll('.jp-InputPrompt')].some(p => p.textContent.includes('*'));
        return k.status === 'idle' && !busy; }""")
    text = page.inner_text(".jp-Notebook")
    assert "Traceback" not in text, "a notebook cell failed"
    assert (
        page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']")
        .filter(has_text="Traceback")
        .count()
        == 0
    )

    app = page.locator(APP)
    app.scroll_into_view_if_needed()
    page.screenshot(path=str(ARTIFACTS / "lab_14-04_before.png"), full_page=False)
    img = page.locator(f"{APP} img.tractorlib-figure")
    before_png = img.screenshot(path=str(ARTIFACTS / "lab_14-04_widget_before.png"))
    before_src = _image_src(page)
    slider = app.locator(".widget-slider").first
    readout = slider.locator(".widget-readout")
    before_value = readout.inner_text()

    # move the drawbar-pull slider with the keyboard on its handle
    handle = slider.locator(".noUi-handle")
    handle.focus()
    for _ in range(3):
        handle.press("PageUp")
    page.wait_for_function(
        "(old) => { const r = document.querySelector("
        f"'{APP} .widget-slider .widget-readout'); "
        "return r && r.textContent.trim() !== old; }",
        arg=before_value.strip(),
    )
    after_value = readout.inner_text()
    assert float(after_value) > float(before_value)
    page.wait_for_function(
        f"(old) => document.querySelector('{APP} img.tractorlib-figure').src !== old",
        arg=before_src,
    )
    page.wait_for_function(f"""() => {{ const i = document.querySelector('{APP} img.tractorlib-figure');
        return i.complete && i.naturalWidth > 300; }}""")
    page.wait_for_function("""() => window.jupyterapp.shell.currentWidget.sessionContext.session
        .kernel.status === 'idle'""")
    # the new figure decoded and painted (two animation frames), not a fixed pause
    page.evaluate(f"""async () => {{
        await document.querySelector('{APP} img.tractorlib-figure').decode();
        await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))); }}""")
    after_png = img.screenshot(path=str(ARTIFACTS / "lab_14-04_widget_after.png"))
    page.screenshot(path=str(ARTIFACTS / "lab_14-04_after.png"), full_page=False)
    assert after_png != before_png, "the figure did not change when the slider moved"
