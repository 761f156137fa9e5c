"""Every notebook opens in JupyterLab unmodified (docs/DECISIONS.md#notebooks-open-clean).

A notebook whose stored metadata differ from what JupyterLab writes on opening (the
kernelspec display name, say) is marked modified the moment it is opened, and a student
closing it is asked whether to save changes they never made. This test starts JupyterLab
on a copy of ``notebooks/``, opens each notebook in headless Chromium, waits until its
kernel is idle and checks that the document is not dirty.
"""

import shutil
from pathlib import Path

import pytest
from lab_helpers import LabServer, launch_chromium

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
TIMEOUT = 180_000  # ms: the machine may be busy


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    from playwright.sync_api import sync_playwright

    root = tmp_path_factory.mktemp("lab-root")
    for nb in NOTEBOOKS:
        shutil.copy(nb, root / nb.name)
    server = LabServer(root, tmp_path_factory.mktemp("lab-work"))
    server.start()
    try:
        with sync_playwright() as p:
            browser = launch_chromium(p)
            try:
                pg = browser.new_page(viewport={"width": 1400, "height": 1000})
                pg.set_default_timeout(TIMEOUT)
                pg.lab = server
                yield pg
            finally:
                browser.close()
    finally:
        server.stop()


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_opens_unmodified(page, notebook):
    page.goto(page.lab.lab_url(notebook.name))
    page.wait_for_function(
        "(name) => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;"
        " return w && w.context && w.context.path.endsWith(name) && w.sessionContext; }",
        arg=notebook.name,
    )
    assert page.locator(".jp-Dialog").count() == 0, "JupyterLab asked for a kernel"
    page.wait_for_function("""() => { const w = window.jupyterapp.shell.currentWidget;
        const s = w.sessionContext.session; return s && s.kernel && s.kernel.status === 'idle'; }""")
    # the kernel's info reply and kernelspec update the notebook's metadata after 'idle':
    # wait for both (their promises), then one task, so that the panel's own handlers of
    # them (registered first) have run
    page.evaluate("""async () => {
        const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
        await Promise.all([kernel.info, kernel.spec]);
        await new Promise(r => setTimeout(r, 0)); }""")
    dirty = page.evaluate("() => window.jupyterapp.shell.currentWidget.context.model.dirty")
    assert dirty is False, f"{notebook.name} is marked modified on opening"
