// Tests the book's atamp highlighter against the highlight.js that mdBook ships; run after `mdbook build book`.
//
// Each built page that has atamp blocks is replayed in a `vm` context: the page's own
// highlight.js build and highlight-atamp script (found by their hashed names in its <script> tags)
// run against a stand-in `document` that holds the page's code blocks, as a browser would run
// them. No browser is needed, and no copy of highlight.js is kept in the repository.
"use strict";

const test = require("node:test");
const assert = require("node:assert");
const fs = require("node:fs");
const path = require("node:path");
const vm = require("node:vm");

const BUILT_BOOK = path.join(__dirname, "book");
const HIGHLIGHTED_LANGUAGES = ["language-atamp", "language-pddl"];

function builtPages(folder = BUILT_BOOK) {
  const pages = [];
  for (const entry of fs.readdirSync(folder, { withFileTypes: true })) {
    const entryPath = path.join(folder, entry.name);
    if (entry.isDirectory()) pages.push(...builtPages(entryPath));
    // print.html repeats every page's blocks.
    else if (entry.name.endsWith(".html") && entry.name !== "print.html") pages.push(entryPath);
  }
  return pages.sort();
}

function decodeHtml(text) {
  const entities = { lt: "<", gt: ">", amp: "&", quot: '"', "#39": "'", "#x27": "'" };
  return text.replace(/&(lt|gt|amp|quot|#39|#x27);/g, (_, name) => entities[name]);
}

/** The page's <pre><code> blocks: { className, text } each. */
function codeBlocks(html) {
  const pattern = /<pre><code class="([^"]*)">([\s\S]*?)<\/code><\/pre>/g;
  return [...html.matchAll(pattern)].map(([, className, body]) => ({ className, text: decodeHtml(body) }));
}

/** A stand-in for a <code> element with just what highlight.js reads and writes. */
function codeElement({ className, text }) {
  return {
    className,
    textContent: text,
    innerHTML: text,
    firstChild: null,
    parentNode: { className: "" },
    classList: { contains: (name) => className.split(/\s+/).includes(name) },
    querySelector(selector) {
      assert.strictEqual(selector, "[class^='hljs-']", `unexpected selector ${selector}`);
      return this.innerHTML.includes('class="hljs-') ? {} : null;
    },
  };
}

/** The script at `src` of `page`, such as `../highlight-abc7f01d.js`, by its pattern. */
function pageScript(page, html, namePattern) {
  const sources = [...html.matchAll(/<script src="([^"]+)"><\/script>/g)].map((match) => match[1]);
  const found = sources.filter((source) => namePattern.test(path.basename(source)));
  assert.strictEqual(found.length, 1, `${page}: scripts ${sources.join(", ")}`);
  return path.resolve(path.dirname(page), found[0]);
}

/** Runs `page`'s highlight.js and highlighter over `elements`; returns the context's hljs. */
function runPageScripts(page, html, elements) {
  const document = {
    querySelectorAll(selector) {
      assert.strictEqual(selector, "code.language-atamp, code.language-pddl");
      return elements.filter((element) => HIGHLIGHTED_LANGUAGES.some((name) => element.classList.contains(name)));
    },
  };
  const context = vm.createContext({ console, document });
  for (const script of [pageScript(page, html, /^highlight-[0-9a-f]+\.js$/), pageScript(page, html, /^highlight-atamp-[0-9a-f]+\.js$/)]) {
    vm.runInContext(fs.readFileSync(script, "utf8"), context, { filename: script });
  }
  return context.hljs;
}

const stripTags = (html) => decodeHtml(html.replace(/<[^>]+>/g, ""));

test("every atamp block of the built book is highlighted, its text unchanged", () => {
  assert.ok(fs.existsSync(BUILT_BOOK), `no ${BUILT_BOOK}: run \`mdbook build book\` first`);
  const seenClasses = new Set();
  let highlighted = 0;
  for (const page of builtPages()) {
    const html = fs.readFileSync(page, "utf8");
    const blocks = codeBlocks(html).filter((block) => block.className.startsWith("language-atamp"));
    if (blocks.length === 0) continue;
    const elements = blocks.map(codeElement);
    runPageScripts(page, html, elements);
    for (const [index, element] of elements.entries()) {
      const where = `${path.relative(BUILT_BOOK, page)}, block ${index + 1} (${blocks[index].className})`;
      assert.match(element.innerHTML, /<span class="hljs-keyword">/, `${where}: no keyword highlighted`);
      assert.strictEqual(stripTags(element.innerHTML), blocks[index].text, `${where}: text changed`);
      seenClasses.add(blocks[index].className);
      highlighted += 1;
    }
  }
  // The book's three info strings, as mdBook writes them into classes.
  for (const className of ["language-atamp", "language-atamp error", "language-atamp check-error"]) {
    assert.ok(seenClasses.has(className), `no block with class \`${className}\` was highlighted`);
  }
  assert.ok(highlighted >= 30, `only ${highlighted} blocks highlighted`);
});

test("each construct gets its highlight.js class", () => {
  const page = path.join(BUILT_BOOK, "tutorial", "first-domain.html");
  const hljs = runPageScripts(page, fs.readFileSync(page, "utf8"), []);
  const source = [
    "; A comment.",
    "(define (domain namo)",
    "  (:requirements :typing)",
    "  (:import std/geometry2d)",
    "  (:types block - body)",
    "  (:predicates (in-way ?o - block ?b - (either block body)))",
    "  (:functions (moved) - number)",
    "  (:action move-aside",
    '    :parameters (?o - block)',
    "    :precondition (and (not (in-way ?o ?o)) (forall (?x - block) (exists (?y - block) (or (in-way ?x ?y)))))",
    "    :effect (and (when (imply (in-way ?o ?o)) (increase (moved) -1.5)) (assign (moved) 2))",
    '    :cost (+ 200 (std/path-length :note "x"))))',
  ].join("\n");
  // highlight.js 10 takes (language, code), 11 takes (code, { language }).
  const html = hljs.versionString.startsWith("10.")
    ? hljs.highlight("atamp", source).value
    : hljs.highlight(source, { language: "atamp" }).value;
  const spans = new Map();
  for (const [, className, escapedText] of html.matchAll(/<span class="hljs-([a-z_]+)">([^<]*)<\/span>/g)) {
    const text = decodeHtml(escapedText);
    if (!spans.has(text)) spans.set(text, new Set());
    spans.get(text).add(className);
  }
  const expected = {
    "; A comment.": "comment",
    define: "keyword",
    domain: "keyword",
    namo: "title",
    ":requirements": "keyword",
    ":typing": "literal",
    "std/geometry2d": "built_in",
    body: "type",
    "in-way": "title",
    either: "keyword",
    moved: "title",
    number: "type",
    "move-aside": "title",
    ":parameters": "symbol",
    "?o": "variable",
    block: "type",
    and: "keyword",
    not: "keyword",
    forall: "keyword",
    exists: "keyword",
    or: "keyword",
    when: "keyword",
    imply: "keyword",
    increase: "keyword",
    assign: "keyword",
    "-1.5": "number",
    "+": "keyword",
    "std/path-length": "built_in",
    '"x"': "string",
  };
  for (const [text, className] of Object.entries(expected)) {
    const classes = spans.has(text) ? [...spans.get(text)] : [];
    assert.ok(classes.includes(className), `\`${text}\`: expected hljs-${className}, got ${classes.join(", ") || "none"}`);
  }
  // A predicate used in a condition is a name at a form's head, not the declaration's title.
  assert.match(html, /\(<span class="hljs-name">in-way<\/span> <span class="hljs-variable">\?x<\/span>/);
  assert.ok(hljs.getLanguage("pddl"), "`pddl` is not an alias of atamp");
});
