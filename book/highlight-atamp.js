// highlight.js languages `atamp` and `pddl` for the book's code blocks, loaded as mdBook's additional-js.
//
// mdBook's book.js highlights every block before this file runs and leaves blocks in languages its
// highlight.js build lacks as plain text, so this file registers the languages and then highlights
// the `language-atamp` and `language-pddl` blocks itself. Info strings such as `atamp,error` become
// the classes `language-atamp error`, which the same selector takes. The patterns mirror the VS Code
// grammar (editors/vscode/syntaxes/atamp.tmLanguage.json) in highlight.js's classes.
(function () {
  "use strict";

  const NAME = "[A-Za-z][A-Za-z0-9_-]*";
  const QUALIFIED_NAME = `${NAME}(?:/${NAME})*`;
  // A word ends where no name character follows, so that `and-then` is not `and`.
  const WORD_END = "(?![A-Za-z0-9_-])";
  // Right after the `(` that opens a form: the head position, whatever spaces come between.
  const AT_HEAD = "(?<=\\(\\s*)";
  // A parenthesised form with at most one level inside: `(at ?x - (either depot city))`.
  const FORM = "\\((?:[^()]|\\([^()]*\\))*\\)";

  const mode = (className, pattern) => ({ className, begin: new RegExp(pattern), relevance: 0 });
  const words = (list) => `(?:${list.join("|")})${WORD_END}`;

  function atamp(hljs) {
    return {
      name: "atamp",
      aliases: ["pddl"],
      case_insensitive: true,
      contains: [
        hljs.COMMENT(";", "$", { relevance: 0 }),
        { className: "string", begin: /"/, end: /"|$/, relevance: 0 },
        mode("keyword", `${AT_HEAD}define${WORD_END}`),
        mode(
          "keyword",
          `(?<=\\(\\s*define\\s+\\(\\s*)${words(["domain", "problem", "tasks", "features", "scene", "module"])}`,
        ),
        mode("title", `(?<=\\(\\s*define\\s+\\(\\s*[A-Za-z]+\\s+)${QUALIFIED_NAME}`),
        // Inside (:requirements …) the keywords are flags; inside (:types …) every name is a type.
        mode("literal", `(?<=\\(\\s*:requirements\\s[^()]*):${NAME}`),
        mode("type", `(?<=\\(\\s*:types\\s[^()]*)${NAME}`),
        // The names that sections declare: actions, samplers and regions by name, predicates and
        // other signatures by the head of their first form.
        mode("title", `(?<=\\(\\s*:(?:action|sampler|region)\\s+)${NAME}`),
        mode("title", `(?<=\\(\\s*:(?:test|observe|derived|builtin|task|region)\\s+\\(\\s*)${NAME}`),
        mode("title", `(?<=\\(\\s*:predicates(?:\\s*${FORM})*\\s*\\(\\s*)${NAME}`),
        mode("title", `(?<=\\(\\s*:(?:functions|state)(?:\\s*${FORM}|\\s+-\\s+${NAME})*\\s*\\(\\s*)${NAME}`),
        mode("keyword", `${AT_HEAD}:${NAME}`),
        mode("symbol", `(?<![A-Za-z0-9_-]):${NAME}`),
        mode("keyword", `(?<=\\(\\s*:metric\\s+)${words(["minimize", "maximize"])}`),
        mode(
          "keyword",
          `${AT_HEAD}${words(["and", "or", "not", "imply", "forall", "exists", "when", "either", "subset-of"])}`,
        ),
        mode("keyword", `${AT_HEAD}${words(["increase", "decrease", "assign", "scale-up", "scale-down"])}`),
        mode("keyword", `${AT_HEAD}(?:<=|>=|=|<|>|[-+*/])(?=[\\s()]|$)`),
        mode("type", `(?<=\\(\\s*(?:either|subset-of)\\s[^()]*)${NAME}`),
        mode("built_in", `(?<![A-Za-z0-9_/-])std/${QUALIFIED_NAME}`),
        mode("name", `${AT_HEAD}${QUALIFIED_NAME}`),
        mode("variable", `\\?${NAME}`),
        // `?x - block`: the type after a free-standing `-` (an operator `-` heads its form).
        mode("type", `(?<=(?:^|\\s)-\\s+)${NAME}`),
        mode("number", "(?<![A-Za-z0-9_?:/.-])-?(?:\\d+(?:\\.\\d*)?|\\.\\d+)(?:e[+-]?\\d+)?(?![A-Za-z0-9_./-])"),
      ],
    };
  }

  hljs.registerLanguage("atamp", atamp);

  // highlight.js 11 renamed highlightBlock to highlightElement; mdBook 0.5.4 ships 10.1.1.
  const highlightElement = (hljs.highlightElement || hljs.highlightBlock).bind(hljs);
  if (typeof document !== "undefined") {
    for (const block of document.querySelectorAll("code.language-atamp, code.language-pddl")) {
      // Left alone if something highlighted it already, so that no block is split twice.
      if (!block.querySelector("[class^='hljs-']")) highlightElement(block);
    }
  }
})();
