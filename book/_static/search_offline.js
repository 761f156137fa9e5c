/* Search snippets from file:// (search page only). Sphinx's search fetches each result page
 * to cut a snippet from it; a page opened from file:// may not fetch() files, so that fails
 * with a console error and shows no snippet. The build writes the pages' text into
 * _static/search_snippets.js (window.tractorlibSnippets: page -> [[section id, text], ...]);
 * this shim answers those fetches from it and leaves every other request alone. */
(function () {
  "use strict";
  var original = window.fetch;
  function escapeHTML(s) {
    return s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
  }
  window.fetch = function (url) {
    var pages = window.tractorlibSnippets;
    var u = String(url);
    var root = document.documentElement.dataset.content_root || "";
    if (pages && u.indexOf(root) === 0) {
      var doc = u.slice(root.length).replace(/\.html(?:[?#].*)?$/, "");
      var sections = pages[doc];
      if (sections) {
        var html = '<div role="main">' + sections.map(function (s) {
          return '<section id="' + escapeHTML(s[0]) + '">' + escapeHTML(s[1]) + "</section>";
        }).join("") + "</div>";
        return Promise.resolve(new Response(html, {headers: {"Content-Type": "text/html"}}));
      }
    }
    return original.apply(this, arguments);
  };
})();
