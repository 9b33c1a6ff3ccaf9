#!/usr/bin/env bash
# Editor test: Neovim and Emacs, set up only with the files under editors/, show the diagnostic
# that `atamp lsp` publishes for a domain broken on purpose; Helix's languages.toml is checked
# for the server it starts (Helix is not packaged for Debian, so it is not run).
#
# The atamp binary comes from $ATAMP (default target/release/atamp). Needs nvim (Debian's
# neovim, 0.7 or later), emacs with Eglot (emacs-nox and elpa-eglot on Emacs 28) and python3
# 3.11 or later (tomllib). Prints one PASS or FAIL line per editor and exits 1 on any failure.
set -euo pipefail
# A relative $ATAMP is taken from where the script was called, as a shell user would expect; the
# default from the repository's root.
caller_dir=$PWD
cd "$(dirname "$0")/.."
repo_root=$PWD

# How long an editor waits for the server's diagnostics, and how long it may run in all (a hung
# server or editor must fail the test, not stall it).
diagnostics_wait_ms=10000
editor_timeout_s=60

ATAMP=${ATAMP:-$repo_root/target/release/atamp}
case "$ATAMP" in
  /*) ;;
  *) ATAMP=$caller_dir/$ATAMP ;;
esac
export ATAMP
if ! "$ATAMP" lsp --help >/dev/null 2>&1; then
  echo "editors-test: $ATAMP has no \`lsp\` subcommand (build it, or set ATAMP)" >&2
  exit 1
fi

work_dir=$(mktemp -d)
trap 'rm -rf "$work_dir"' EXIT
# The editors get a home of their own, so that they neither read the user's configuration nor
# leave logs and caches behind.
editor_home=$work_dir/home
mkdir -p "$editor_home"

# A copy of the NAMO domain with one precondition naming a predicate that does not exist.
domain_dir=$work_dir/namo
mkdir -p "$domain_dir"
cp domains/namo/*.atamp "$domain_dir/"
broken_file=$domain_dir/namo.atamp
sed -i 's/(not (in-way ?o ?b))/(not (in-wya ?o ?b))/' "$broken_file"
if [ "$(grep -c 'in-wya' "$broken_file")" != 1 ]; then
  echo "editors-test: the sed above no longer breaks exactly one line of $broken_file" >&2
  exit 1
fi
expected_line=$(grep -n 'in-wya' "$broken_file" | cut -d: -f1)
expected_code=atamp::resolve::unknown_predicate

# `atamp check` is what the server must agree with: make sure it reports the break where the
# editors are expected to show it, so that a failure below is the editor's or the server's.
check_output=$("$ATAMP" check --format plain "$broken_file" 2>&1 || true)
if ! grep -qF "namo.atamp:$expected_line:" <<<"$check_output" ||
  ! grep -qF "[$expected_code]" <<<"$check_output"; then
  echo "editors-test: \`atamp check\` does not report $expected_code on line $expected_line:" >&2
  echo "$check_output" >&2
  exit 1
fi

n_passed=0
n_failed=0

# Reports one editor's result: passes when its report file has a diagnostic line
# "LINE ... [CODE] ..." for the broken line; otherwise prints the report and the editor's log.
judge_report() {
  local editor=$1 report_file=$2 log_file=$3
  if [ -f "$report_file" ] &&
    grep -qE "^$expected_line .*\[$expected_code\]" "$report_file"; then
    echo "PASS $editor: $expected_code on line $expected_line"
    n_passed=$((n_passed + 1))
  else
    echo "FAIL $editor: no $expected_code on line $expected_line"
    echo "  diagnostics shown:"
    sed 's/^/    /' "$report_file" 2>/dev/null || echo "    (none written)"
    echo "  editor output:"
    sed 's/^/    /' "$log_file" 2>/dev/null || true
    n_failed=$((n_failed + 1))
  fi
}

fail_missing() {
  echo "FAIL $1: \`$2\` not found ($3)"
  n_failed=$((n_failed + 1))
}

# --- Neovim: editors/neovim/atamp.lua as the whole configuration.
cat >"$work_dir/nvim-report.lua" <<'LUA'
-- Waits for the server's diagnostics on the current buffer, writes them as "LINE [CODE]
-- MESSAGE" lines (1-based, as atamp check prints them) and quits, with an error if none came.
local wait_ms = tonumber(vim.env.DIAGNOSTICS_WAIT_MS)
local arrived = vim.wait(wait_ms, function()
  return #vim.diagnostic.get(0) > 0
end, 100)
local lines = {}
for _, diagnostic in ipairs(vim.diagnostic.get(0)) do
  local message = diagnostic.message:gsub('\n', ' | ')
  local code = diagnostic.code or ''
  table.insert(lines, string.format('%d [%s] %s', diagnostic.lnum + 1, code, message))
end
vim.fn.writefile(lines, vim.env.REPORT_FILE)
vim.cmd(arrived and 'qall!' or 'cquit!')
LUA
if command -v nvim >/dev/null; then
  (
    cd "$domain_dir"
    HOME=$editor_home XDG_CONFIG_HOME=$editor_home/.config XDG_DATA_HOME=$editor_home/.local/share \
      XDG_STATE_HOME=$editor_home/.local/state XDG_CACHE_HOME=$editor_home/.cache \
      REPORT_FILE=$work_dir/nvim.report DIAGNOSTICS_WAIT_MS=$diagnostics_wait_ms \
      timeout "$editor_timeout_s" nvim --headless -n -i NONE \
      --cmd "lua vim.g.atamp_lsp_cmd = { vim.env.ATAMP, 'lsp' }" \
      -u "$repo_root/editors/neovim/atamp.lua" \
      -c "luafile $work_dir/nvim-report.lua" "$broken_file"
  ) </dev/null >"$work_dir/nvim.log" 2>&1 || true
  # Neovim 0.7 logs the client's failures (a server that would not start) here.
  cat "$editor_home/.cache/nvim/lsp.log" >>"$work_dir/nvim.log" 2>/dev/null || true
  judge_report neovim "$work_dir/nvim.report" "$work_dir/nvim.log"
else
  fail_missing neovim nvim "apt-get install neovim"
fi

# --- Emacs: editors/emacs/atamp-eglot.el loaded as its commentary says, Eglot from the system.
cat >"$work_dir/emacs-report.el" <<'ELISP'
;;; emacs-report.el --- Writes Eglot's diagnostics for the broken file  -*- lexical-binding: t; -*-

;; `emacs -Q' skips Debian's site start-up, which is what activates elpa-eglot; Emacs 29 and
;; later have Eglot built in, and there the folder is absent.
(require 'package)
(let ((debian-elpa-dir "/usr/share/emacs/site-lisp/elpa"))
  (when (file-directory-p debian-elpa-dir)
    (setq package-directory-list (list debian-elpa-dir))))
(package-initialize)
(require 'flymake)

(load (expand-file-name "editors/emacs/atamp-eglot.el" (getenv "REPO_ROOT")) nil t)
(setq atamp-lsp-program (getenv "ATAMP"))
(add-hook 'atamp-mode-hook #'eglot-ensure)
(find-file (getenv "BROKEN_FILE"))

;; Batch Emacs has no command loop, so run the hook that `eglot-ensure' waits on to connect, and
;; start Flymake by hand (it defers its first check to the next command).
(let ((deadline (+ (float-time) (/ (string-to-number (getenv "DIAGNOSTICS_WAIT_MS")) 1000.0))))
  (while (and (null (flymake-diagnostics)) (< (float-time) deadline))
    (run-hooks 'post-command-hook)
    (when (bound-and-true-p flymake-mode)
      (flymake-start))
    (accept-process-output nil 0.1)))

(let* ((diagnostics (flymake-diagnostics))
       ;; Lines are counted in the file's buffer, before `with-temp-file' makes another current.
       (report-lines
        (mapcar (lambda (diagnostic)
                  (format "%d %s\n"
                          (line-number-at-pos (flymake-diagnostic-beg diagnostic))
                          (replace-regexp-in-string
                           "\n" " | " (flymake-diagnostic-text diagnostic))))
                diagnostics)))
  (with-temp-file (getenv "REPORT_FILE")
    (apply #'insert report-lines))
  (when (eglot-current-server)
    (ignore-errors (eglot-shutdown (eglot-current-server) nil 3)))
  (kill-emacs (if diagnostics 0 1)))
ELISP
if command -v emacs >/dev/null; then
  (
    cd "$domain_dir"
    HOME=$editor_home REPO_ROOT=$repo_root BROKEN_FILE=$broken_file \
      REPORT_FILE=$work_dir/emacs.report DIAGNOSTICS_WAIT_MS=$diagnostics_wait_ms \
      timeout "$editor_timeout_s" emacs --batch -Q -l "$work_dir/emacs-report.el"
  ) </dev/null >"$work_dir/emacs.log" 2>&1 || true
  # Eglot 1.9 deletes the server's process right after the `exit` notification, so the log's
  # "Server exited with status 9" is no sign of a crash.
  judge_report emacs "$work_dir/emacs.report" "$work_dir/emacs.log"
else
  fail_missing emacs emacs "apt-get install emacs-nox elpa-eglot"
fi

# --- Helix: the configuration is read as Helix reads it, a TOML file, and its server checked.
if command -v python3 >/dev/null; then
  if helix_output=$(python3 - "$repo_root/editors/helix/languages.toml" 2>&1 <<'PYTHON'
"""Checks that Helix's languages.toml starts `atamp lsp` for .atamp and .pddl files."""
import sys
import tomllib

with open(sys.argv[1], "rb") as toml_file:
    config = tomllib.load(toml_file)
server = config["language-server"]["atamp"]
assert server["command"] == "atamp" and server["args"] == ["lsp"], server
languages = {language["name"]: language for language in config["language"]}
for name, file_types in [("atamp", ["atamp"]), ("pddl", ["pddl"])]:
    language = languages[name]
    assert language["file-types"] == file_types, language
    assert language["language-servers"] == ["atamp"], language
    assert language["comment-token"] == ";", language
    assert language["scope"] == f"source.{name}", language
PYTHON
  ); then
    echo "PASS helix: languages.toml runs \`atamp lsp\` for .atamp and .pddl (not run: no hx)"
    n_passed=$((n_passed + 1))
  else
    echo "FAIL helix: editors/helix/languages.toml"
    sed 's/^/    /' <<<"$helix_output"
    n_failed=$((n_failed + 1))
  fi
else
  fail_missing helix python3 "apt-get install python3"
fi

echo "editors-test: $n_passed passed, $n_failed failed"
[ "$n_failed" = 0 ]
