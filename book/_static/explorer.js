/* Offline explorers of the tractorlib book (no framework, no network, works from file://).
 *
 * Each <div class="tl-explorer" data-explorer="NAME" data-base="URL/"> gets the sliders
 * of the manifest window.tractorlibExplorers[NAME] (written at build time by
 * tractorlib.widgets.explorer and loaded by a <script> tag, since a file:// page cannot
 * fetch JSON). Every slider is an <input type="range"> over the indices of its grid
 * values (a toggle is a check box); moving one shows the frame the live app rendered at
 * those values, with its on-figure message and readout. No physics here: only a file name.
 *
 * Narrow screens (below 600 px): the frame's panels (manifest "panels", the columns of the
 * figure as fractions of its width) are shown one under the other, each a crop of the same
 * frame at about its drawn size; a tap on the figure (or the "Enlarge" button) opens the
 * whole frame at full size in a dialog. Readout values never break inside a value.
 *
 * For tests: the root element's data-frame is the frame shown; data-shown-at the
 * performance.now() at which its image had loaded.
 */
(function () {
  "use strict";
  var registry = (window.tractorlibExplorers = window.tractorlibExplorers || {});

  function pad(i, n) {
    var s = String(i);
    while (s.length < n) s = "0" + s;
    return s;
  }

  function valueText(axis, i) {
    return axis.labels[i] + (axis.unit && axis.kind !== "toggle" ? " " + axis.unit : "");
  }

  function init(root) {
    var m = registry[root.getAttribute("data-explorer")];
    if (!m || root.getAttribute("data-ready")) return;
    var base = root.getAttribute("data-base");
    var img = root.querySelector("img.tl-explorer-frame");
    var box = root.querySelector(".tl-explorer-controls");
    var message = root.querySelector(".tl-explorer-message");
    var readout = root.querySelector(".tl-explorer-readout");
    var state = m.axes.map(function (a) { return a.default; });
    var strides = [];
    var stride = 1;
    for (var k = m.axes.length - 1; k >= 0; k--) {
      strides[k] = stride;
      stride *= m.axes[k].values.length;
    }
    var cache = {};
    var figure = root.querySelector(".tl-explorer-figure");
    var panelBox = root.querySelector(".tl-explorer-panels");
    var panelImgs = [];
    var narrow = window.matchMedia ? window.matchMedia("(max-width: 600px)") : null;
    var panels = m.panels && m.panels.length > 1 ? m.panels : null;
    if (panelBox && panels) {
      panels.forEach(function (p) {
        var box = document.createElement("div");
        box.className = "tl-explorer-panel";
        box.tabIndex = 0;  // a panel wider than the screen scrolls, also by keyboard
        var im = document.createElement("img");
        im.alt = "";
        box.appendChild(im);
        panelBox.appendChild(box);
        panelImgs.push(im);
      });
    }
    // each panel as wide as the screen, or wider (then it scrolls sideways) so that the
    // figure's smallest text is about 10 CSS px
    function sizePanels() {
      var full = img.naturalWidth;
      if (!full || !panelImgs.length) return;
      var small = m.min_text_px || 10;
      panels.forEach(function (p, k) {
        var box = panelImgs[k].parentElement;
        var fit = box.clientWidth / ((p[1] - p[0]) * full);
        var scale = Math.max(fit, 10 / small);
        panelImgs[k].style.width = (full * scale).toFixed(1) + "px";
        panelImgs[k].style.marginLeft = (-p[0] * full * scale).toFixed(1) + "px";
        panelImgs[k].style.marginRight = (-(1 - p[1]) * full * scale).toFixed(1) + "px";
      });
    }
    function layout() {
      var on = !!(panels && narrow && narrow.matches);
      root.classList.toggle("tl-narrow", on);
      if (panelBox) panelBox.hidden = !on;
      if (on) sizePanels();
    }
    img.addEventListener("load", function () { if (root.classList.contains("tl-narrow")) sizePanels(); });
    layout();
    if (narrow) {
      if (narrow.addEventListener) narrow.addEventListener("change", layout);
      else if (narrow.addListener) narrow.addListener(layout);
    }
    // a tap on the figure, or the button, shows the whole frame at full size
    var dialog = root.querySelector("dialog.tl-explorer-zoom");
    var zoomImg = null; // made on the first tap: an <img> without a source is no image
    function enlarge() {
      if (!dialog) return;
      if (!zoomImg) {
        zoomImg = document.createElement("img");
        dialog.appendChild(zoomImg);
      }
      zoomImg.src = img.getAttribute("src");
      zoomImg.alt = img.alt;
      if (dialog.showModal) dialog.showModal();
      else dialog.setAttribute("open", "");
    }
    if (dialog) {
      var open = root.querySelector(".tl-explorer-enlarge");
      if (open) open.addEventListener("click", enlarge);
      figure.addEventListener("click", enlarge);
      dialog.addEventListener("click", function (e) {
        if (e.target === dialog || e.target.closest(".tl-explorer-close") ||
            e.target === zoomImg) dialog.close();
      });
    }

    function url(i) { return base + "f" + pad(i, m.pad) + "." + m.ext; }
    function index(st) {
      var i = 0;
      for (var k = 0; k < st.length; k++) i += st[k] * strides[k];
      return i;
    }
    function preload(i) {
      if (i < 0 || i >= m.frames || cache[i]) return;
      var im = new Image();
      im.decoding = "async";
      im.src = url(i);
      cache[i] = im;
    }
    // the frames one or two steps away along any slider, and its two ends (Home, End),
    // so that the next key press finds its frame loaded
    function preloadNeighbours() {
      for (var k = 0; k < state.length; k++) {
        var n = m.axes[k].values.length;
        var steps = [state[k] - 2, state[k] - 1, state[k] + 1, state[k] + 2, 0, n - 1];
        for (var s = 0; s < steps.length; s++) {
          var j = steps[s];
          if (j === state[k] || j < 0 || j >= n) continue;
          var st = state.slice();
          st[k] = j;
          preload(index(st));
        }
      }
    }

    var id = root.id || "tl-explorer-" + m.app;
    var inputs = [];
    var outputs = [];
    m.axes.forEach(function (axis, k) {
      var row = document.createElement("div");
      row.className = "tl-explorer-control";
      var input = document.createElement("input");
      input.id = id + "-" + axis.name;
      input.name = axis.name;
      var label = document.createElement("label");
      label.htmlFor = input.id;
      label.textContent = axis.label;
      var out = document.createElement("output");
      out.htmlFor = input.id;
      out.id = input.id + "-value";
      if (axis.kind === "toggle") {
        input.type = "checkbox";
        input.checked = state[k] === 1;
        input.addEventListener("change", function () {
          state[k] = input.checked ? 1 : 0;
          show();
        });
        row.appendChild(input);
        row.appendChild(label);
      } else {
        input.type = "range";
        input.min = 0;
        input.max = axis.values.length - 1;
        input.step = 1;
        input.value = state[k];
        input.setAttribute("aria-describedby", out.id);
        input.addEventListener("input", function () {
          state[k] = Number(input.value);
          show();
        });
        row.appendChild(label);
        row.appendChild(input);
      }
      row.appendChild(out);
      box.appendChild(row);
      inputs.push(input);
      outputs.push(out);
    });
    if (m.fixed && m.fixed.length) {
      var fixed = document.createElement("p");
      fixed.className = "tl-explorer-fixed";
      fixed.textContent = "Held fixed: " + m.fixed.map(function (f) {
        return f[0] + " " + f[1];
      }).join(", ") + ".";
      box.appendChild(fixed);
    }

    img.addEventListener("load", function () {
      if (img.getAttribute("data-frame") === root.getAttribute("data-frame")) {
        root.setAttribute("data-shown-at", String(performance.now()));
        root.setAttribute("data-shown", root.getAttribute("data-frame"));
      }
    });

    // one line per readout line, one unbreakable box per value ("R_f 43.4 kN")
    function showReadout(text) {
      while (readout.firstChild) readout.removeChild(readout.firstChild);
      text.split("\n").forEach(function (line) {
        var row = document.createElement("span");
        row.className = "tl-readout-line";
        var items = [];  // [name or "", value]
        var name = "";
        line.trim().split(/\s{2,}/).forEach(function (item) {
          // a name without a number ("front wheels lift at pull") goes with the value after it
          if (!/\d/.test(item)) name = name ? name + " " + item : item;
          else { items.push([name, item]); name = ""; }
        });
        if (name) items.push([name, ""]);
        items.forEach(function (it) {
          var cell = document.createElement("span");
          cell.className = "tl-readout-item";
          if (it[0]) cell.appendChild(document.createTextNode(it[0] + " "));
          if (it[1]) {
            var value = document.createElement("span");
            value.className = "tl-readout-value";  // never broken inside
            value.textContent = it[1].replace(/ /g, "\u00a0");
            cell.appendChild(value);
          }
          row.appendChild(cell);
          row.appendChild(document.createTextNode(" "));
        });
        readout.appendChild(row);
      });
    }

    function show() {
      var i = index(state);
      root.setAttribute("data-frame", String(i));
      m.axes.forEach(function (axis, k) {
        var text = valueText(axis, state[k]);
        outputs[k].textContent = text;
        if (axis.kind !== "toggle") inputs[k].setAttribute("aria-valuetext", text);
      });
      var msg = m.texts[m.messages[i]];
      message.textContent = msg;
      message.hidden = !msg;
      var text = m.texts[m.readouts[i]];
      showReadout(text);
      // the text alternative: the settings, the key numbers and the message
      img.alt = "Figure of the " + m.app.replace(/_/g, " ") + " app at " +
        m.axes.map(function (a, k) { return a.label + " " + valueText(a, state[k]); }).join(", ") +
        ". " + text.split("\n").map(function (l) { return l.trim().split(/\s{2,}/).join(", "); })
          .join("; ") + "." + (msg ? " " + msg : "");
      if (panelBox) panelBox.setAttribute("aria-label", img.alt);
      img.setAttribute("data-frame", String(i));
      var src = url(i);
      panelImgs.forEach(function (p) { if (p.getAttribute("src") !== src) p.src = src; });
      if (img.getAttribute("src") !== src) img.setAttribute("src", src);
      else if (img.complete) {
        root.setAttribute("data-shown-at", String(performance.now()));
        root.setAttribute("data-shown", String(i));
      }
      preloadNeighbours();
    }

    root.setAttribute("data-ready", "1");
    show();
  }

  function start() {
    var roots = document.querySelectorAll(".tl-explorer[data-explorer]");
    for (var i = 0; i < roots.length; i++) init(roots[i]);
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
