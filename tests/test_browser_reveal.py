"""Real browser: after Restart Kernel and Run All, JupyterLab shows no worked solution.

JupyterLab (``lab_helpers.LabServer``) serves a temporary folder holding a copy of
``notebooks/homework.ipynb`` and a personal notebook written by
``tractorlib.homework.notebook.personal_notebook`` (variant 7); Debian's Chromium drives
it through Playwright. For each notebook the test restarts the kernel and runs all cells
(``notebook:restart-run-all``, the dialog accepted), waits for the kernel to be idle with
no cell queued and for every reveal button to be drawn, and reads the page's visible text
(``innerText``: collapsed sources show only their first line). None of the key's values
and conclusions (``reveal_helpers.give_aways``, derived from the answer key of that
notebook's variant) may be in it beyond what the statements state. It then clicks the
button of one problem and checks that this problem's answers are now shown, inside that
button's output only, while every other reveal output stays empty and the rest of the page
still shows no answer.

The notebook view renders every cell (``windowingMode: none``), so ``innerText`` sees the
whole notebook, not only the cells in the viewport. Waits are for events (an element, the
kernel idle), never fixed sleeps.
"""

import json
import re
import shutil
from pathlib import Path

import nbformat
import pytest
from lab_helpers import LabServer, launch_chromium
from reveal_helpers import leaks, statements_text, value_shown

from tractorlib.homework import variant
from tractorlib.homework.notebook import answer_ids, personal_notebook
from tractorlib.homework.reveal import notebook_blocks

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
HOMEWORK = ROOT / "notebooks" / "homework.ipynb"
ARTIFACTS = ROOT / "tests" / "artifacts"
TIMEOUT = 240_000  # ms: generous, the machine may be busy
SEED = 7
#: notebook name -> (variant seed, the problem revealed)
CASES = {"homework.ipynb": (None, "14.6"), "personal-7.ipynb": (SEED, "14.10")}


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    root = tmp_path_factory.mktemp("lab-root")
    shutil.copy(HOMEWORK, root / HOMEWORK.name)
    personal_notebook(SEED, root / "personal-7.ipynb")
    work = tmp_path_factory.mktemp("lab-work")
    # render every cell (no windowing), so the page text is the whole notebook's
    tracker = work / "settings" / "@jupyterlab" / "notebook-extension"
    tracker.mkdir(parents=True)
    (tracker / "tracker.jupyterlab-settings").write_text(json.dumps({"windowingMode": "none"}))
    server = LabServer(root, work)
    server.start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        b = launch_chromium(p)
        try:
            yield b
        finally:
            b.close()


#: the open notebook (the visible panel only)
NB = ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook"
_IDLE = """() => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
    const s = w && w.sessionContext && w.sessionContext.session;
    const busy = [...document.querySelectorAll('.jp-InputPrompt')]
        .some(p => p.textContent.includes('*'));
    return s && s.kernel && s.kernel.status === 'idle' && !busy; }"""


def _open_and_run_all(page, lab, name, buttons):
    # a workspace of its own, reset: only this notebook open (no tab restored from before)
    page.goto(f"{lab.url}/lab/workspaces/{Path(name).stem}/tree/{name}?reset&token={lab.token}")
    page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell")
    page.wait_for_function(
        "() => window.jupyterapp && window.jupyterapp.shell.currentWidget "
        "&& window.jupyterapp.shell.currentWidget.sessionContext"
    )
    dlg = page.locator(".jp-Dialog .jp-mod-accept")  # kernel choice, only if asked
    if dlg.count():
        dlg.first.click()
    page.wait_for_function(_IDLE)
    page.evaluate("() => { window.jupyterapp.commands.execute('notebook:restart-run-all'); }")
    page.wait_for_selector(".jp-Dialog .jp-mod-accept")  # "Restart kernel?"
    page.locator(".jp-Dialog .jp-mod-accept").click()
    # every reveal button drawn, the last cell run, the kernel idle
    page.wait_for_function(
        f"(n) => document.querySelectorAll('{NB} button.tl-reveal').length === n",
        arg=buttons,
    )
    page.wait_for_function(_IDLE)


def _outputs(page):
    return page.eval_on_selector_all(f"{NB} .tl-reveal-output", "els => els.map(e => e.innerText)")


@pytest.mark.parametrize("name", list(CASES))
def test_run_all_shows_no_solution_until_one_is_revealed(lab, browser, name):
    seed, problem = CASES[name]
    v = variant(seed)
    blocks = [b.key for b in notebook_blocks(nbformat.read(lab.root / name, as_version=4))]
    assert problem in blocks
    allowed = statements_text(v)

    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    page.set_default_timeout(TIMEOUT)
    try:
        _open_and_run_all(page, lab, name, len(blocks))
        text = page.inner_text(NB)
        stem = Path(name).stem
        page.screenshot(path=str(ARTIFACTS / f"reveal_{stem}_before.png"))
        assert "Traceback" not in text, "a notebook cell failed"
        # the page shows this notebook, run: its statements and answer cells are there
        assert "Problem 14.11" in text and 'check("14.11a.us", ...)' in text
        assert leaks(text, v, allowed) == [], "Run All shows an answer"
        assert all(not o.strip() for o in _outputs(page))

        # reveal one problem
        button = page.locator(f"{NB} button.tl-reveal", has_text=f"({problem})")
        assert button.count() == 1
        button.click()
        index = blocks.index(problem)
        page.wait_for_function(
            f"(i) => {{ const o = document.querySelectorAll('{NB} .tl-reveal-output')[i];"
            " return o && o.innerText.trim().length > 0; }",
            arg=index,
        )
        page.wait_for_function(_IDLE)
        page.wait_for_selector(
            f"{NB} button.tl-reveal:has-text('Hide the worked solution ({problem})')"
        )
        outputs = _outputs(page)
        shown = outputs[index]
        assert "Traceback" not in shown
        others = [k for k, o in zip(blocks, outputs) if o.strip() and k != problem]
        assert others == [], "another solution appeared"
        ids = answer_ids(problem)
        assert [a for a in ids if not value_shown(shown, v.answers[a])] == []
        after = page.inner_text(NB)
        page.screenshot(path=str(ARTIFACTS / f"reveal_{stem}_after.png"))
        rest = after.replace(shown, "")
        assert len(rest) < len(after)
        assert leaks(rest, v, allowed) == [], "outside the revealed solution: an answer"
        # and the answers of the revealed problem are now on the page
        assert [a for a, _ in leaks(after, v, allowed) if a in ids]
        assert not re.search(r"\bTraceback\b", after)
    finally:
        context.close()
