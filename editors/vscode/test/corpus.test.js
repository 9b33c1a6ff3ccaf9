// The grammar over real files: every shipped .atamp and .pddl file, every book snippet that parses
// and the IPC corpus tokenize into balanced forms with nothing marked invalid. The assertion files
// under grammar/ pin the scopes; this catches what they cannot foresee, such as a rule that
// swallows a `)` and leaves the rest of a domain in the wrong form.
"use strict";

const test = require("node:test");
const assert = require("node:assert");
const fs = require("node:fs");
const path = require("node:path");
const textmate = require("vscode-textmate");
const oniguruma = require("vscode-oniguruma");

const EXTENSION_ROOT = path.join(__dirname, "..");
const REPOSITORY_ROOT = path.join(EXTENSION_ROOT, "..", "..");
// Where the Rust corpus tests find the IPC files (tests/support/corpus.rs): third-party data
// outside the repository, named by ATAMP_BENCHMARKS or beside the checkout.
const BENCHMARKS_ROOT = process.env.ATAMP_BENCHMARKS || path.join(REPOSITORY_ROOT, "..", "shared", "benchmarks");
const CORPUS_FOLDERS = ["domains", "stdlib", "tests/fixtures"];
// `atamp,error` snippets are broken on purpose; the other two kinds parse (tests/book.rs).
const PARSING_SNIPPET_INFO = new Set(["atamp", "atamp,check-error", "pddl"]);

/** The grammars as the manifest contributes them, by scope name. */
function contributedGrammarPaths() {
  const manifest = require(path.join(EXTENSION_ROOT, "package.json"));
  const byScope = new Map();
  for (const grammar of manifest.contributes.grammars) {
    byScope.set(grammar.scopeName, path.join(EXTENSION_ROOT, grammar.path));
  }
  return byScope;
}

async function loadRegistry() {
  const wasm = fs.readFileSync(require.resolve("vscode-oniguruma/release/onig.wasm"));
  await oniguruma.loadWASM(wasm.buffer.slice(wasm.byteOffset, wasm.byteOffset + wasm.byteLength));
  const grammarPaths = contributedGrammarPaths();
  return new textmate.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (text) => new oniguruma.OnigString(text),
    }),
    loadGrammar: async (scopeName) => {
      const grammarPath = grammarPaths.get(scopeName);
      return grammarPath ? textmate.parseRawGrammar(fs.readFileSync(grammarPath, "utf8"), grammarPath) : null;
    },
  });
}

function filesUnder(folder, extensions) {
  const found = [];
  for (const entry of fs.readdirSync(folder, { withFileTypes: true })) {
    const entryPath = path.join(folder, entry.name);
    if (entry.isDirectory()) found.push(...filesUnder(entryPath, extensions));
    else if (extensions.includes(path.extname(entry.name))) found.push(entryPath);
  }
  return found.sort();
}

/** The book's fenced snippets that parse: { name, text, firstLine } each. */
function bookSnippets() {
  const snippets = [];
  for (const page of filesUnder(path.join(REPOSITORY_ROOT, "book", "src"), [".md"])) {
    let current = null;
    fs.readFileSync(page, "utf8").split("\n").forEach((line, index) => {
      if (!line.startsWith("```")) {
        if (current) current.lines.push(line);
      } else if (current) {
        if (PARSING_SNIPPET_INFO.has(current.info)) {
          const name = `${path.relative(REPOSITORY_ROOT, page)}:${current.firstLine}`;
          snippets.push({ name, text: current.lines.join("\n"), firstLine: current.firstLine });
        }
        current = null;
      } else {
        current = { info: line.slice(3).trim(), lines: [], firstLine: index + 2 };
      }
    });
  }
  return snippets;
}

/** The first problem with `text` under `grammar`, as "line N: …", or null when there is none. */
function firstProblem(grammar, text, firstLine) {
  const rootDepth = grammar.tokenizeLine("", textmate.INITIAL).ruleStack.depth;
  let state = textmate.INITIAL;
  const lines = text.split("\n");
  for (const [index, line] of lines.entries()) {
    const result = grammar.tokenizeLine(line, state);
    for (const token of result.tokens) {
      const invalid = token.scopes.find((scope) => scope.startsWith("invalid."));
      if (invalid) {
        const word = line.slice(token.startIndex, token.endIndex);
        return `line ${firstLine + index}: \`${word}\` is ${invalid}`;
      }
    }
    state = result.ruleStack;
  }
  const unclosed = state.depth - rootDepth;
  return unclosed === 0 ? null : `ends inside ${unclosed} unclosed rule(s)`;
}

/** The two grammars, loaded once for all the tests. */
const grammars = loadRegistry().then(async (registry) => ({
  atamp: await registry.loadGrammar("source.atamp"),
  pddl: await registry.loadGrammar("source.pddl"),
}));

test("shipped files and book snippets tokenize balanced, with nothing invalid", async (t) => {
  const { atamp, pddl } = await grammars;
  const files = CORPUS_FOLDERS.flatMap((folder) =>
    filesUnder(path.join(REPOSITORY_ROOT, folder), [".atamp", ".pddl"]),
  );
  assert.ok(files.length >= 10, `only ${files.length} files found under ${CORPUS_FOLDERS}`);
  for (const file of files) {
    const grammar = file.endsWith(".pddl") ? pddl : atamp;
    const problem = firstProblem(grammar, fs.readFileSync(file, "utf8"), 1);
    assert.strictEqual(problem, null, `${path.relative(REPOSITORY_ROOT, file)}: ${problem}`);
  }
  const snippets = bookSnippets();
  assert.ok(snippets.length >= 20, `only ${snippets.length} atamp snippets found in the book`);
  for (const snippet of snippets) {
    const problem = firstProblem(atamp, snippet.text, snippet.firstLine);
    assert.strictEqual(problem, null, `${snippet.name}: ${problem}`);
  }
  t.diagnostic(`${files.length} files and ${snippets.length} book snippets`);
});

test("the IPC corpus tokenizes balanced, with nothing invalid", async (t) => {
  if (!fs.existsSync(path.join(BENCHMARKS_ROOT, "ipc"))) {
    const message = `the IPC corpus was not found at ${BENCHMARKS_ROOT} (set ATAMP_BENCHMARKS to the folder holding ipc/)`;
    // As the Rust corpus tests do: CI must have the corpus; elsewhere the skip is said out loud.
    assert.ok(!process.env.CI, message);
    t.skip(message);
    return;
  }
  const { pddl } = await grammars;
  const files = filesUnder(BENCHMARKS_ROOT, [".pddl"]);
  assert.ok(files.length >= 80, `only ${files.length} corpus files under ${BENCHMARKS_ROOT}`);
  const failures = [];
  for (const file of files) {
    const problem = firstProblem(pddl, fs.readFileSync(file, "utf8"), 1);
    if (problem) failures.push(`${path.relative(BENCHMARKS_ROOT, file)}: ${problem}`);
  }
  assert.deepStrictEqual(failures, []);
  t.diagnostic(`${files.length} corpus files`);
});
